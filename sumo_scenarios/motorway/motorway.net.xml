<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T07:26:35.131705+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="motorway.nod.xml"/>
        <edge-files value="motorway.edg.xml"/>
        <connection-files value="motorway.con.xml"/>
    </input>

    <output>
        <output-file value="motorway.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-25.00,17000.00,0.00" origBoundary="0.00,-25.00,17000.00,0.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="29.16" length="10.08" shape="1998.38,-1.63 2001.54,-11.20"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="36.11" length="3.10" shape="1998.51,-8.00 2001.54,-8.00"/>
        <lane id=":A1_1_1" index="1" speed="36.11" length="3.10" shape="1998.44,-4.80 2001.54,-4.80"/>
        <lane id=":A1_1_2" index="2" speed="36.11" length="3.10" shape="1998.38,-1.60 2001.54,-1.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="36.11" length="8.00" shape="2296.00,-8.00 2304.00,-8.00"/>
        <lane id=":A2_0_1" index="1" speed="36.11" length="8.00" shape="2296.00,-4.80 2304.00,-4.80"/>
        <lane id=":A2_0_2" index="2" speed="36.11" length="8.00" shape="2296.00,-1.60 2304.00,-1.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="36.11" length="8.00" shape="4996.00,-4.80 5004.00,-4.80"/>
        <lane id=":A3_0_1" index="1" speed="36.11" length="8.00" shape="4996.00,-1.60 5004.00,-1.60"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="29.16" length="7.08" shape="6498.43,-1.63 6501.53,-8.00"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="36.11" length="3.07" shape="6498.49,-4.80 6501.53,-4.80"/>
        <lane id=":A4_1_1" index="1" speed="36.11" length="3.07" shape="6498.43,-1.60 6501.53,-1.60"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="29.16" length="7.05" shape="9498.49,-8.00 9501.51,-1.63"/>
    </edge>
    <edge id=":A5_1" function="internal">
        <lane id=":A5_1_0" index="0" speed="36.11" length="2.99" shape="9498.49,-4.80 9501.45,-4.80"/>
        <lane id=":A5_1_1" index="1" speed="36.11" length="2.99" shape="9498.49,-1.60 9501.51,-1.60"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="29.16" length="7.08" shape="11498.43,-1.63 11501.53,-8.00"/>
    </edge>
    <edge id=":A6_1" function="internal">
        <lane id=":A6_1_0" index="0" speed="36.11" length="3.07" shape="11498.49,-4.80 11501.53,-4.80"/>
        <lane id=":A6_1_1" index="1" speed="36.11" length="3.07" shape="11498.43,-1.60 11501.53,-1.60"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="36.11" length="8.00" shape="11796.00,-4.80 11804.00,-4.80"/>
        <lane id=":A7_0_1" index="1" speed="36.11" length="8.00" shape="11796.00,-1.60 11804.00,-1.60"/>
    </edge>

    <edge id="m1" from="A0" to="A1" priority="-1">
        <lane id="m1_0" index="0" speed="36.11" length="1998.44" shape="0.00,-8.00 1998.51,-8.00"/>
        <lane id="m1_1" index="1" speed="36.11" length="1998.44" shape="0.00,-4.80 1998.44,-4.80"/>
        <lane id="m1_2" index="2" speed="36.11" length="1998.44" shape="0.00,-1.60 1998.38,-1.60"/>
    </edge>
    <edge id="m2" from="A1" to="A2" priority="-1">
        <lane id="m2_0" index="0" speed="36.11" length="294.46" acceleration="1" shape="2001.54,-11.20 2296.00,-11.20"/>
        <lane id="m2_1" index="1" speed="36.11" length="294.46" shape="2001.54,-8.00 2296.00,-8.00"/>
        <lane id="m2_2" index="2" speed="36.11" length="294.46" shape="2001.54,-4.80 2296.00,-4.80"/>
        <lane id="m2_3" index="3" speed="36.11" length="294.46" shape="2001.54,-1.60 2296.00,-1.60"/>
    </edge>
    <edge id="m3" from="A2" to="A3" priority="-1">
        <lane id="m3_0" index="0" speed="36.11" length="2692.00" shape="2304.00,-8.00 4996.00,-8.00"/>
        <lane id="m3_1" index="1" speed="36.11" length="2692.00" shape="2304.00,-4.80 4996.00,-4.80"/>
        <lane id="m3_2" index="2" speed="36.11" length="2692.00" shape="2304.00,-1.60 4996.00,-1.60"/>
    </edge>
    <edge id="m4" from="A3" to="A4" priority="-1">
        <lane id="m4_0" index="0" speed="36.11" length="1494.46" shape="5004.00,-4.80 6498.49,-4.80"/>
        <lane id="m4_1" index="1" speed="36.11" length="1494.46" shape="5004.00,-1.60 6498.43,-1.60"/>
    </edge>
    <edge id="m5" from="A4" to="A5" priority="-1">
        <lane id="m5_0" index="0" speed="36.11" length="2996.96" acceleration="1" shape="6501.53,-8.00 9498.49,-8.00"/>
        <lane id="m5_1" index="1" speed="36.11" length="2996.96" shape="6501.53,-4.80 9498.49,-4.80"/>
        <lane id="m5_2" index="2" speed="36.11" length="2996.96" shape="6501.53,-1.60 9498.49,-1.60"/>
    </edge>
    <edge id="m6" from="A5" to="A6" priority="-1">
        <lane id="m6_0" index="0" speed="36.11" length="1996.98" shape="9501.45,-4.80 11498.49,-4.80"/>
        <lane id="m6_1" index="1" speed="36.11" length="1996.98" shape="9501.51,-1.60 11498.43,-1.60"/>
    </edge>
    <edge id="m7" from="A6" to="A7" priority="-1">
        <lane id="m7_0" index="0" speed="36.11" length="294.47" acceleration="1" shape="11501.53,-8.00 11796.00,-8.00"/>
        <lane id="m7_1" index="1" speed="36.11" length="294.47" shape="11501.53,-4.80 11796.00,-4.80"/>
        <lane id="m7_2" index="2" speed="36.11" length="294.47" shape="11501.53,-1.60 11796.00,-1.60"/>
    </edge>
    <edge id="m8" from="A7" to="A8" priority="-1">
        <lane id="m8_0" index="0" speed="36.11" length="5196.00" shape="11804.00,-4.80 17000.00,-4.80"/>
        <lane id="m8_1" index="1" speed="36.11" length="5196.00" shape="11804.00,-1.60 17000.00,-1.60"/>
    </edge>
    <edge id="r1" from="R1" to="A1" priority="-1">
        <lane id="r1_0" index="0" speed="22.22" length="1198.61" shape="800.03,-26.60 1998.38,-1.63"/>
    </edge>
    <edge id="r2" from="R2" to="A4" priority="-1">
        <lane id="r2_0" index="0" speed="22.22" length="1198.66" shape="5300.03,-26.60 6498.43,-1.63"/>
    </edge>
    <edge id="r3" from="R3" to="A6" priority="-1">
        <lane id="r3_0" index="0" speed="22.22" length="1198.66" shape="10300.03,-26.60 11498.43,-1.63"/>
    </edge>
    <edge id="x1" from="A5" to="X1" priority="-1">
        <lane id="x1_0" index="0" speed="22.22" length="1198.72" shape="9501.51,-1.63 10699.97,-26.60"/>
    </edge>

    <junction id="A0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="A1" type="priority" x="2000.00" y="0.00" incLanes="r1_0 m1_0 m1_1 m1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_1_2" shape="2001.54,0.00 2001.54,-12.80 1998.54,-9.60 1998.34,-0.03">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="2300.00" y="0.00" incLanes="m2_0 m2_1 m2_2 m2_3" intLanes=":A2_0_0 :A2_0_1 :A2_0_2" shape="2304.00,0.00 2304.00,-9.60 2300.97,-10.43 2299.03,-11.97 2297.79,-12.56 2296.00,-12.80 2296.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="5000.00" y="0.00" incLanes="m3_0 m3_1 m3_2" intLanes=":A3_0_0 :A3_0_1" shape="5004.00,0.00 5004.00,-6.40 5000.97,-7.23 4999.03,-8.77 4997.79,-9.36 4996.00,-9.60 4996.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="6500.00" y="0.00" incLanes="r2_0 m4_0 m4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1" shape="6501.53,0.00 6501.53,-9.60 6498.53,-6.40 6498.39,-0.03">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A5" type="priority" x="9500.00" y="0.00" incLanes="m5_0 m5_1 m5_2" intLanes=":A5_0_0 :A5_1_0 :A5_1_1" shape="9501.54,0.00 9501.48,-3.23 9498.49,-9.60 9498.49,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A6" type="priority" x="11500.00" y="0.00" incLanes="r3_0 m6_0 m6_1" intLanes=":A6_0_0 :A6_1_0 :A6_1_1" shape="11501.53,0.00 11501.53,-9.60 11498.53,-6.40 11498.39,-0.03">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A7" type="priority" x="11800.00" y="0.00" incLanes="m7_0 m7_1 m7_2" intLanes=":A7_0_0 :A7_0_1" shape="11804.00,0.00 11804.00,-6.40 11800.97,-7.23 11799.03,-8.77 11797.79,-9.36 11796.00,-9.60 11796.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A8" type="dead_end" x="17000.00" y="0.00" incLanes="m8_0 m8_1" intLanes="" shape="17000.00,-6.40 17000.00,0.00"/>
    <junction id="R1" type="dead_end" x="800.00" y="-25.00" incLanes="" intLanes="" shape="800.00,-25.00 800.07,-28.20"/>
    <junction id="R2" type="dead_end" x="5300.00" y="-25.00" incLanes="" intLanes="" shape="5300.00,-25.00 5300.07,-28.20"/>
    <junction id="R3" type="dead_end" x="10300.00" y="-25.00" incLanes="" intLanes="" shape="10300.00,-25.00 10300.07,-28.20"/>
    <junction id="X1" type="dead_end" x="10700.00" y="-25.00" incLanes="x1_0" intLanes="" shape="10699.93,-28.20 10700.00,-25.00"/>

    <connection from="m1" to="m2" fromLane="0" toLane="1" via=":A1_1_0" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="1" toLane="2" via=":A1_1_1" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="2" toLane="3" via=":A1_1_2" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="1" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="2" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="3" toLane="2" via=":A2_0_2" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="1" toLane="0" via=":A3_0_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="2" toLane="1" via=":A3_0_1" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="0" toLane="1" via=":A4_1_0" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="1" toLane="2" via=":A4_1_1" dir="s" state="M"/>
    <connection from="m5" to="x1" fromLane="0" toLane="0" via=":A5_0_0" dir="s" state="M"/>
    <connection from="m5" to="m6" fromLane="1" toLane="0" via=":A5_1_0" dir="s" state="M"/>
    <connection from="m5" to="m6" fromLane="2" toLane="1" via=":A5_1_1" dir="s" state="M"/>
    <connection from="m6" to="m7" fromLane="0" toLane="1" via=":A6_1_0" dir="s" state="M"/>
    <connection from="m6" to="m7" fromLane="1" toLane="2" via=":A6_1_1" dir="s" state="M"/>
    <connection from="m7" to="m8" fromLane="1" toLane="0" via=":A7_0_0" dir="s" state="M"/>
    <connection from="m7" to="m8" fromLane="2" toLane="1" via=":A7_0_1" dir="s" state="M"/>
    <connection from="r1" to="m2" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="r2" to="m5" fromLane="0" toLane="0" via=":A4_0_0" dir="s" state="M"/>
    <connection from="r3" to="m7" fromLane="0" toLane="0" via=":A6_0_0" dir="s" state="M"/>

    <connection from=":A1_0" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="m2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="m2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_1" to="m2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A2_0" to="m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="m3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="m3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_0" to="m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="m5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_1" to="m5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A5_0" to="x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_1" to="m6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_1" to="m6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_0" to="m7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_1" to="m7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A6_1" to="m7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A7_0" to="m8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="m8" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
