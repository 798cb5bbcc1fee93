<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T08:13:45.103529+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="hilly.nod.xml"/>
        <edge-files value="hilly.edg.xml"/>
    </input>

    <output>
        <output-file value="hilly.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,18000.00,0.00" origBoundary="0.00,0.00,18000.00,0.00" projParameter="!"/>

    <edge id=":h1_0" function="internal">
        <lane id=":h1_0_0" index="0" speed="36.11" length="0.10" shape="2000.00,-4.80,100.00 2000.00,-4.80,100.00"/>
        <lane id=":h1_0_1" index="1" speed="36.11" length="0.10" shape="2000.00,-1.60,100.00 2000.00,-1.60,100.00"/>
    </edge>
    <edge id=":h10_0" function="internal">
        <lane id=":h10_0_0" index="0" speed="36.11" length="0.10" shape="12500.00,-4.80,120.00 12500.00,-4.80,120.00"/>
        <lane id=":h10_0_1" index="1" speed="36.11" length="0.10" shape="12500.00,-1.60,120.00 12500.00,-1.60,120.00"/>
    </edge>
    <edge id=":h11_0" function="internal">
        <lane id=":h11_0_0" index="0" speed="36.11" length="0.10" shape="13500.00,-4.80,90.00 13500.00,-4.80,90.00"/>
        <lane id=":h11_0_1" index="1" speed="36.11" length="0.10" shape="13500.00,-1.60,90.00 13500.00,-1.60,90.00"/>
    </edge>
    <edge id=":h2_0" function="internal">
        <lane id=":h2_0_0" index="0" speed="36.11" length="0.10" shape="3500.00,-4.80,145.00 3500.00,-4.80,145.00"/>
        <lane id=":h2_0_1" index="1" speed="36.11" length="0.10" shape="3500.00,-1.60,145.00 3500.00,-1.60,145.00"/>
    </edge>
    <edge id=":h3_0" function="internal">
        <lane id=":h3_0_0" index="0" speed="36.11" length="0.10" shape="4500.00,-4.80,145.00 4500.00,-4.80,145.00"/>
        <lane id=":h3_0_1" index="1" speed="36.11" length="0.10" shape="4500.00,-1.60,145.00 4500.00,-1.60,145.00"/>
    </edge>
    <edge id=":h4_0" function="internal">
        <lane id=":h4_0_0" index="0" speed="36.11" length="0.10" shape="6000.00,-4.80,100.00 6000.00,-4.80,100.00"/>
        <lane id=":h4_0_1" index="1" speed="36.11" length="0.10" shape="6000.00,-1.60,100.00 6000.00,-1.60,100.00"/>
    </edge>
    <edge id=":h5_0" function="internal">
        <lane id=":h5_0_0" index="0" speed="36.11" length="0.10" shape="7000.00,-4.80,100.00 7000.00,-4.80,100.00"/>
        <lane id=":h5_0_1" index="1" speed="36.11" length="0.10" shape="7000.00,-1.60,100.00 7000.00,-1.60,100.00"/>
    </edge>
    <edge id=":h6_0" function="internal">
        <lane id=":h6_0_0" index="0" speed="36.11" length="0.10" shape="8000.00,-4.80,140.00 8000.00,-4.80,140.00"/>
        <lane id=":h6_0_1" index="1" speed="36.11" length="0.10" shape="8000.00,-1.60,140.00 8000.00,-1.60,140.00"/>
    </edge>
    <edge id=":h7_0" function="internal">
        <lane id=":h7_0_0" index="0" speed="36.11" length="0.10" shape="8500.00,-4.80,140.00 8500.00,-4.80,140.00"/>
        <lane id=":h7_0_1" index="1" speed="36.11" length="0.10" shape="8500.00,-1.60,140.00 8500.00,-1.60,140.00"/>
    </edge>
    <edge id=":h8_0" function="internal">
        <lane id=":h8_0_0" index="0" speed="36.11" length="0.10" shape="10500.00,-4.80,90.00 10500.00,-4.80,90.00"/>
        <lane id=":h8_0_1" index="1" speed="36.11" length="0.10" shape="10500.00,-1.60,90.00 10500.00,-1.60,90.00"/>
    </edge>
    <edge id=":h9_0" function="internal">
        <lane id=":h9_0_0" index="0" speed="36.11" length="0.10" shape="11500.00,-4.80,90.00 11500.00,-4.80,90.00"/>
        <lane id=":h9_0_1" index="1" speed="36.11" length="0.10" shape="11500.00,-1.60,90.00 11500.00,-1.60,90.00"/>
    </edge>

    <edge id="g0" from="h0" to="h1" priority="-1">
        <lane id="g0_0" index="0" speed="36.11" length="2000.00" shape="0.00,-4.80,100.00 2000.00,-4.80,100.00"/>
        <lane id="g0_1" index="1" speed="36.11" length="2000.00" shape="0.00,-1.60,100.00 2000.00,-1.60,100.00"/>
    </edge>
    <edge id="g1" from="h1" to="h2" priority="-1">
        <lane id="g1_0" index="0" speed="36.11" length="1500.67" shape="2000.00,-4.80,100.00 3500.00,-4.80,145.00"/>
        <lane id="g1_1" index="1" speed="36.11" length="1500.67" shape="2000.00,-1.60,100.00 3500.00,-1.60,145.00"/>
    </edge>
    <edge id="g10" from="h10" to="h11" priority="-1">
        <lane id="g10_0" index="0" speed="36.11" length="1000.45" shape="12500.00,-4.80,120.00 13500.00,-4.80,90.00"/>
        <lane id="g10_1" index="1" speed="36.11" length="1000.45" shape="12500.00,-1.60,120.00 13500.00,-1.60,90.00"/>
    </edge>
    <edge id="g11" from="h11" to="h12" priority="-1">
        <lane id="g11_0" index="0" speed="36.11" length="4500.00" shape="13500.00,-4.80,90.00 18000.00,-4.80,90.00"/>
        <lane id="g11_1" index="1" speed="36.11" length="4500.00" shape="13500.00,-1.60,90.00 18000.00,-1.60,90.00"/>
    </edge>
    <edge id="g2" from="h2" to="h3" priority="-1">
        <lane id="g2_0" index="0" speed="36.11" length="1000.00" shape="3500.00,-4.80,145.00 4500.00,-4.80,145.00"/>
        <lane id="g2_1" index="1" speed="36.11" length="1000.00" shape="3500.00,-1.60,145.00 4500.00,-1.60,145.00"/>
    </edge>
    <edge id="g3" from="h3" to="h4" priority="-1">
        <lane id="g3_0" index="0" speed="36.11" length="1500.67" shape="4500.00,-4.80,145.00 6000.00,-4.80,100.00"/>
        <lane id="g3_1" index="1" speed="36.11" length="1500.67" shape="4500.00,-1.60,145.00 6000.00,-1.60,100.00"/>
    </edge>
    <edge id="g4" from="h4" to="h5" priority="-1">
        <lane id="g4_0" index="0" speed="36.11" length="1000.00" shape="6000.00,-4.80,100.00 7000.00,-4.80,100.00"/>
        <lane id="g4_1" index="1" speed="36.11" length="1000.00" shape="6000.00,-1.60,100.00 7000.00,-1.60,100.00"/>
    </edge>
    <edge id="g5" from="h5" to="h6" priority="-1">
        <lane id="g5_0" index="0" speed="36.11" length="1000.80" shape="7000.00,-4.80,100.00 8000.00,-4.80,140.00"/>
        <lane id="g5_1" index="1" speed="36.11" length="1000.80" shape="7000.00,-1.60,100.00 8000.00,-1.60,140.00"/>
    </edge>
    <edge id="g6" from="h6" to="h7" priority="-1">
        <lane id="g6_0" index="0" speed="36.11" length="500.00" shape="8000.00,-4.80,140.00 8500.00,-4.80,140.00"/>
        <lane id="g6_1" index="1" speed="36.11" length="500.00" shape="8000.00,-1.60,140.00 8500.00,-1.60,140.00"/>
    </edge>
    <edge id="g7" from="h7" to="h8" priority="-1">
        <lane id="g7_0" index="0" speed="36.11" length="2000.62" shape="8500.00,-4.80,140.00 10500.00,-4.80,90.00"/>
        <lane id="g7_1" index="1" speed="36.11" length="2000.62" shape="8500.00,-1.60,140.00 10500.00,-1.60,90.00"/>
    </edge>
    <edge id="g8" from="h8" to="h9" priority="-1">
        <lane id="g8_0" index="0" speed="36.11" length="1000.00" shape="10500.00,-4.80,90.00 11500.00,-4.80,90.00"/>
        <lane id="g8_1" index="1" speed="36.11" length="1000.00" shape="10500.00,-1.60,90.00 11500.00,-1.60,90.00"/>
    </edge>
    <edge id="g9" from="h9" to="h10" priority="-1">
        <lane id="g9_0" index="0" speed="36.11" length="1000.45" shape="11500.00,-4.80,90.00 12500.00,-4.80,120.00"/>
        <lane id="g9_1" index="1" speed="36.11" length="1000.45" shape="11500.00,-1.60,90.00 12500.00,-1.60,120.00"/>
    </edge>

    <junction id="h0" type="dead_end" x="0.00" y="0.00" z="100.00" incLanes="" intLanes="" shape="0.00,0.00,100.00 0.00,-6.40,100.00"/>
    <junction id="h1" type="priority" x="2000.00" y="0.00" z="100.00" incLanes="g0_0 g0_1" intLanes=":h1_0_0 :h1_0_1" shape="2000.00,0.00,100.00 2000.00,-6.40,100.00 2000.00,0.00,100.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h10" type="priority" x="12500.00" y="0.00" z="120.00" incLanes="g9_0 g9_1" intLanes=":h10_0_0 :h10_0_1" shape="12500.00,0.00,120.00 12500.00,-6.40,120.00 12500.00,0.00,120.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h11" type="priority" x="13500.00" y="0.00" z="90.00" incLanes="g10_0 g10_1" intLanes=":h11_0_0 :h11_0_1" shape="13500.00,0.00,90.00 13500.00,-6.40,90.00 13500.00,0.00,90.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h12" type="dead_end" x="18000.00" y="0.00" z="90.00" incLanes="g11_0 g11_1" intLanes="" shape="18000.00,-6.40,90.00 18000.00,0.00,90.00"/>
    <junction id="h2" type="priority" x="3500.00" y="0.00" z="145.00" incLanes="g1_0 g1_1" intLanes=":h2_0_0 :h2_0_1" shape="3500.00,0.00,145.00 3500.00,-6.40,145.00 3500.00,0.00,145.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h3" type="priority" x="4500.00" y="0.00" z="145.00" incLanes="g2_0 g2_1" intLanes=":h3_0_0 :h3_0_1" shape="4500.00,0.00,145.00 4500.00,-6.40,145.00 4500.00,0.00,145.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h4" type="priority" x="6000.00" y="0.00" z="100.00" incLanes="g3_0 g3_1" intLanes=":h4_0_0 :h4_0_1" shape="6000.00,0.00,100.00 6000.00,-6.40,100.00 6000.00,0.00,100.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h5" type="priority" x="7000.00" y="0.00" z="100.00" incLanes="g4_0 g4_1" intLanes=":h5_0_0 :h5_0_1" shape="7000.00,0.00,100.00 7000.00,-6.40,100.00 7000.00,0.00,100.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h6" type="priority" x="8000.00" y="0.00" z="140.00" incLanes="g5_0 g5_1" intLanes=":h6_0_0 :h6_0_1" shape="8000.00,0.00,140.00 8000.00,-6.40,140.00 8000.00,0.00,140.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h7" type="priority" x="8500.00" y="0.00" z="140.00" incLanes="g6_0 g6_1" intLanes=":h7_0_0 :h7_0_1" shape="8500.00,0.00,140.00 8500.00,-6.40,140.00 8500.00,0.00,140.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h8" type="priority" x="10500.00" y="0.00" z="90.00" incLanes="g7_0 g7_1" intLanes=":h8_0_0 :h8_0_1" shape="10500.00,0.00,90.00 10500.00,-6.40,90.00 10500.00,0.00,90.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h9" type="priority" x="11500.00" y="0.00" z="90.00" incLanes="g8_0 g8_1" intLanes=":h9_0_0 :h9_0_1" shape="11500.00,0.00,90.00 11500.00,-6.40,90.00 11500.00,0.00,90.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="g0" to="g1" fromLane="0" toLane="0" via=":h1_0_0" dir="s" state="M"/>
    <connection from="g0" to="g1" fromLane="1" toLane="1" via=":h1_0_1" dir="s" state="M"/>
    <connection from="g1" to="g2" fromLane="0" toLane="0" via=":h2_0_0" dir="s" state="M"/>
    <connection from="g1" to="g2" fromLane="1" toLane="1" via=":h2_0_1" dir="s" state="M"/>
    <connection from="g10" to="g11" fromLane="0" toLane="0" via=":h11_0_0" dir="s" state="M"/>
    <connection from="g10" to="g11" fromLane="1" toLane="1" via=":h11_0_1" dir="s" state="M"/>
    <connection from="g2" to="g3" fromLane="0" toLane="0" via=":h3_0_0" dir="s" state="M"/>
    <connection from="g2" to="g3" fromLane="1" toLane="1" via=":h3_0_1" dir="s" state="M"/>
    <connection from="g3" to="g4" fromLane="0" toLane="0" via=":h4_0_0" dir="s" state="M"/>
    <connection from="g3" to="g4" fromLane="1" toLane="1" via=":h4_0_1" dir="s" state="M"/>
    <connection from="g4" to="g5" fromLane="0" toLane="0" via=":h5_0_0" dir="s" state="M"/>
    <connection from="g4" to="g5" fromLane="1" toLane="1" via=":h5_0_1" dir="s" state="M"/>
    <connection from="g5" to="g6" fromLane="0" toLane="0" via=":h6_0_0" dir="s" state="M"/>
    <connection from="g5" to="g6" fromLane="1" toLane="1" via=":h6_0_1" dir="s" state="M"/>
    <connection from="g6" to="g7" fromLane="0" toLane="0" via=":h7_0_0" dir="s" state="M"/>
    <connection from="g6" to="g7" fromLane="1" toLane="1" via=":h7_0_1" dir="s" state="M"/>
    <connection from="g7" to="g8" fromLane="0" toLane="0" via=":h8_0_0" dir="s" state="M"/>
    <connection from="g7" to="g8" fromLane="1" toLane="1" via=":h8_0_1" dir="s" state="M"/>
    <connection from="g8" to="g9" fromLane="0" toLane="0" via=":h9_0_0" dir="s" state="M"/>
    <connection from="g8" to="g9" fromLane="1" toLane="1" via=":h9_0_1" dir="s" state="M"/>
    <connection from="g9" to="g10" fromLane="0" toLane="0" via=":h10_0_0" dir="s" state="M"/>
    <connection from="g9" to="g10" fromLane="1" toLane="1" via=":h10_0_1" dir="s" state="M"/>

    <connection from=":h1_0" to="g1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1_0" to="g1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h10_0" to="g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h10_0" to="g10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h11_0" to="g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h11_0" to="g11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2_0" to="g2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2_0" to="g2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3_0" to="g3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3_0" to="g3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4_0" to="g4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4_0" to="g4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h5_0" to="g5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h5_0" to="g5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h6_0" to="g6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h6_0" to="g6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h7_0" to="g7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h7_0" to="g7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h8_0" to="g8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h8_0" to="g8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h9_0" to="g9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h9_0" to="g9" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
