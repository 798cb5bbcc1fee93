<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T16:57:06.004115+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge.nod.xml"/>
        <edge-files value="merge.edg.xml"/>
        <connection-files value="merge.con.xml"/>
    </input>

    <output>
        <output-file value="merge.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,3000.00,80.00" origBoundary="0.00,0.00,3000.00,80.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="500.00,-8.00 500.00,-8.00"/>
        <lane id=":m1_0_1" index="1" speed="36.10" length="0.10" shape="500.00,-4.80 500.00,-4.80"/>
        <lane id=":m1_0_2" index="2" speed="36.10" length="0.10" shape="500.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="1000.00,-8.00 1000.00,-8.00"/>
        <lane id=":m2_0_1" index="1" speed="36.10" length="0.10" shape="1000.00,-4.80 1000.00,-4.80"/>
        <lane id=":m2_0_2" index="2" speed="36.10" length="0.10" shape="1000.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id=":m3_0" function="internal">
        <lane id=":m3_0_0" index="0" allow="passenger truck" speed="36.10" length="17.82" shape="1482.18,-8.00 1500.00,-8.00"/>
        <lane id=":m3_0_1" index="1" speed="36.10" length="17.82" shape="1482.18,-4.80 1500.00,-4.80"/>
        <lane id=":m3_0_2" index="2" speed="36.10" length="17.82" shape="1482.18,-1.60 1500.00,-1.60"/>
    </edge>
    <edge id=":m3_3" function="internal">
        <lane id=":m3_3_0" index="0" disallow="passenger truck" speed="30.55" length="17.82" shape="1482.22,1.93 1485.81,1.46 1489.61,1.39 1494.16,1.51 1500.00,1.60"/>
    </edge>
    <edge id=":m4_0" function="internal">
        <lane id=":m4_0_0" index="0" allow="passenger truck" speed="36.10" length="8.20" shape="1996.00,-8.00 2004.00,-8.00"/>
        <lane id=":m4_0_1" index="1" speed="36.10" length="8.20" shape="1996.00,-4.80 2004.00,-4.80"/>
        <lane id=":m4_0_2" index="2" speed="36.10" length="8.20" shape="1996.00,-1.60 2004.00,-1.60"/>
        <lane id=":m4_0_3" index="3" speed="36.10" length="8.20" shape="1996.00,1.60 1998.46,1.10 2000.00,-0.00 2001.54,-1.10 2004.00,-1.60"/>
    </edge>
    <edge id=":m5_0" function="internal">
        <lane id=":m5_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="2500.00,-8.00 2500.00,-8.00"/>
        <lane id=":m5_0_1" index="1" speed="36.10" length="0.10" shape="2500.00,-4.80 2500.00,-4.80"/>
        <lane id=":m5_0_2" index="2" speed="36.10" length="0.10" shape="2500.00,-1.60 2500.00,-1.60"/>
    </edge>

    <edge id="m0" from="m0" to="m1" priority="10">
        <lane id="m0_0" index="0" allow="passenger truck" speed="36.10" length="500.00" shape="0.00,-8.00 500.00,-8.00"/>
        <lane id="m0_1" index="1" speed="36.10" length="500.00" shape="0.00,-4.80 500.00,-4.80"/>
        <lane id="m0_2" index="2" speed="36.10" length="500.00" shape="0.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="m1" from="m1" to="m2" priority="10">
        <lane id="m1_0" index="0" allow="passenger truck" speed="36.10" length="500.00" shape="500.00,-8.00 1000.00,-8.00"/>
        <lane id="m1_1" index="1" speed="36.10" length="500.00" shape="500.00,-4.80 1000.00,-4.80"/>
        <lane id="m1_2" index="2" speed="36.10" length="500.00" shape="500.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id="m2" from="m2" to="m3" priority="10">
        <lane id="m2_0" index="0" allow="passenger truck" speed="36.10" length="482.18" shape="1000.00,-8.00 1482.18,-8.00"/>
        <lane id="m2_1" index="1" speed="36.10" length="482.18" shape="1000.00,-4.80 1482.18,-4.80"/>
        <lane id="m2_2" index="2" speed="36.10" length="482.18" shape="1000.00,-1.60 1482.18,-1.60"/>
    </edge>
    <edge id="m3" from="m3" to="m4" priority="10" shape="1500.00,3.20 2000.00,3.20">
        <lane id="m3_0" index="0" allow="passenger truck" speed="36.10" length="496.00" shape="1500.00,-8.00 1996.00,-8.00"/>
        <lane id="m3_1" index="1" speed="36.10" length="496.00" shape="1500.00,-4.80 1996.00,-4.80"/>
        <lane id="m3_2" index="2" speed="36.10" length="496.00" shape="1500.00,-1.60 1996.00,-1.60"/>
        <lane id="m3_3" index="3" speed="36.10" length="496.00" shape="1500.00,1.60 1996.00,1.60"/>
    </edge>
    <edge id="m4" from="m4" to="m5" priority="10">
        <lane id="m4_0" index="0" allow="passenger truck" speed="36.10" length="496.00" shape="2004.00,-8.00 2500.00,-8.00"/>
        <lane id="m4_1" index="1" speed="36.10" length="496.00" shape="2004.00,-4.80 2500.00,-4.80"/>
        <lane id="m4_2" index="2" speed="36.10" length="496.00" shape="2004.00,-1.60 2500.00,-1.60"/>
    </edge>
    <edge id="m5" from="m5" to="m6" priority="10">
        <lane id="m5_0" index="0" allow="passenger truck" speed="36.10" length="500.00" shape="2500.00,-8.00 3000.00,-8.00"/>
        <lane id="m5_1" index="1" speed="36.10" length="500.00" shape="2500.00,-4.80 3000.00,-4.80"/>
        <lane id="m5_2" index="2" speed="36.10" length="500.00" shape="2500.00,-1.60 3000.00,-1.60"/>
    </edge>
    <edge id="ramp" from="r0" to="m3" priority="5">
        <lane id="ramp_0" index="0" disallow="passenger truck" speed="25.00" length="390.10" shape="1099.69,78.43 1482.22,1.93"/>
    </edge>

    <junction id="m0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="m1" type="priority" x="500.00" y="0.00" incLanes="m0_0 m0_1 m0_2" intLanes=":m1_0_0 :m1_0_1 :m1_0_2" shape="500.00,0.00 500.00,-9.60 500.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="1000.00" y="0.00" incLanes="m1_0 m1_1 m1_2" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="1000.00,0.00 1000.00,-9.60 1000.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m3" type="priority" x="1500.00" y="0.00" incLanes="m2_0 m2_1 m2_2 ramp_0" intLanes=":m3_0_0 :m3_0_1 :m3_0_2 :m3_3_0" shape="1500.00,3.20 1500.00,-9.60 1482.18,-9.60 1482.18,0.00 1481.90,0.36 1482.53,3.49 1486.19,2.88 1488.92,2.66 1491.20,2.70 1493.49,2.90 1496.27,3.10">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m4" type="priority" x="2000.00" y="0.00" incLanes="m3_0 m3_1 m3_2 m3_3" intLanes=":m4_0_0 :m4_0_1 :m4_0_2 :m4_0_3" shape="2004.00,0.00 2004.00,-9.60 1996.00,-9.60 1996.00,3.20 1999.03,2.37 2000.97,0.83 2002.21,0.24">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="m5" type="priority" x="2500.00" y="0.00" incLanes="m4_0 m4_1 m4_2" intLanes=":m5_0_0 :m5_0_1 :m5_0_2" shape="2500.00,0.00 2500.00,-9.60 2500.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m6" type="dead_end" x="3000.00" y="0.00" incLanes="m5_0 m5_1 m5_2" intLanes="" shape="3000.00,-9.60 3000.00,0.00"/>
    <junction id="r0" type="dead_end" x="1100.00" y="80.00" incLanes="" intLanes="" shape="1100.00,80.00 1099.37,76.86"/>

    <connection from="m0" to="m1" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="1" toLane="1" via=":m1_0_1" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="2" toLane="2" via=":m1_0_2" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="2" toLane="2" via=":m2_0_2" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="0" toLane="0" via=":m3_0_0" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="1" toLane="1" via=":m3_0_1" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="2" toLane="2" via=":m3_0_2" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="0" toLane="0" via=":m4_0_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="1" toLane="1" via=":m4_0_1" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="2" toLane="2" via=":m4_0_2" dir="s" state="m"/>
    <connection from="m3" to="m4" fromLane="3" toLane="2" via=":m4_0_3" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="0" toLane="0" via=":m5_0_0" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="1" toLane="1" via=":m5_0_1" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="2" toLane="2" via=":m5_0_2" dir="s" state="M"/>
    <connection from="ramp" to="m3" fromLane="0" toLane="3" via=":m3_3_0" dir="s" state="M"/>

    <connection from=":m1_0" to="m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_0" to="m1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m1_0" to="m1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m2_0" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="m2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="m2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m3_0" to="m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3_0" to="m3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3_0" to="m3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m3_3" to="m3" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":m4_0" to="m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m4_0" to="m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_0" to="m4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m4_0" to="m4" fromLane="3" toLane="2" dir="s" state="M"/>
    <connection from=":m5_0" to="m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m5_0" to="m5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m5_0" to="m5" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
