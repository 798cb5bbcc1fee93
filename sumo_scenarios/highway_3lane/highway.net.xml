<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T16:48:50.958377+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway.nod.xml"/>
        <edge-files value="highway.edg.xml"/>
    </input>

    <output>
        <output-file value="highway.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,16000.00,0.00" origBoundary="0.00,0.00,16000.00,0.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="4000.00,-8.00 4000.00,-8.00"/>
        <lane id=":n1_0_1" index="1" speed="36.10" length="0.10" shape="4000.00,-4.80 4000.00,-4.80"/>
        <lane id=":n1_0_2" index="2" speed="36.10" length="0.10" shape="4000.00,-1.60 4000.00,-1.60"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="8000.00,-8.00 8000.00,-8.00"/>
        <lane id=":n2_0_1" index="1" speed="36.10" length="0.10" shape="8000.00,-4.80 8000.00,-4.80"/>
        <lane id=":n2_0_2" index="2" speed="36.10" length="0.10" shape="8000.00,-1.60 8000.00,-1.60"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="passenger truck" speed="36.10" length="0.10" shape="12000.00,-8.00 12000.00,-8.00"/>
        <lane id=":n3_0_1" index="1" speed="36.10" length="0.10" shape="12000.00,-4.80 12000.00,-4.80"/>
        <lane id=":n3_0_2" index="2" speed="36.10" length="0.10" shape="12000.00,-1.60 12000.00,-1.60"/>
    </edge>

    <edge id="e0" from="n0" to="n1" priority="10">
        <lane id="e0_0" index="0" allow="passenger truck" speed="36.10" length="4000.00" shape="0.00,-8.00 4000.00,-8.00"/>
        <lane id="e0_1" index="1" speed="36.10" length="4000.00" shape="0.00,-4.80 4000.00,-4.80"/>
        <lane id="e0_2" index="2" speed="36.10" length="4000.00" shape="0.00,-1.60 4000.00,-1.60"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="10">
        <lane id="e1_0" index="0" allow="passenger truck" speed="36.10" length="4000.00" shape="4000.00,-8.00 8000.00,-8.00"/>
        <lane id="e1_1" index="1" speed="36.10" length="4000.00" shape="4000.00,-4.80 8000.00,-4.80"/>
        <lane id="e1_2" index="2" speed="36.10" length="4000.00" shape="4000.00,-1.60 8000.00,-1.60"/>
    </edge>
    <edge id="e2" from="n2" to="n3" priority="10">
        <lane id="e2_0" index="0" allow="passenger truck" speed="36.10" length="4000.00" shape="8000.00,-8.00 12000.00,-8.00"/>
        <lane id="e2_1" index="1" speed="36.10" length="4000.00" shape="8000.00,-4.80 12000.00,-4.80"/>
        <lane id="e2_2" index="2" speed="36.10" length="4000.00" shape="8000.00,-1.60 12000.00,-1.60"/>
    </edge>
    <edge id="e3" from="n3" to="n4" priority="10">
        <lane id="e3_0" index="0" allow="passenger truck" speed="36.10" length="4000.00" shape="12000.00,-8.00 16000.00,-8.00"/>
        <lane id="e3_1" index="1" speed="36.10" length="4000.00" shape="12000.00,-4.80 16000.00,-4.80"/>
        <lane id="e3_2" index="2" speed="36.10" length="4000.00" shape="12000.00,-1.60 16000.00,-1.60"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="n1" type="priority" x="4000.00" y="0.00" incLanes="e0_0 e0_1 e0_2" intLanes=":n1_0_0 :n1_0_1 :n1_0_2" shape="4000.00,0.00 4000.00,-9.60 4000.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="8000.00" y="0.00" incLanes="e1_0 e1_1 e1_2" intLanes=":n2_0_0 :n2_0_1 :n2_0_2" shape="8000.00,0.00 8000.00,-9.60 8000.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="12000.00" y="0.00" incLanes="e2_0 e2_1 e2_2" intLanes=":n3_0_0 :n3_0_1 :n3_0_2" shape="12000.00,0.00 12000.00,-9.60 12000.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n4" type="dead_end" x="16000.00" y="0.00" incLanes="e3_0 e3_1 e3_2" intLanes="" shape="16000.00,-9.60 16000.00,0.00"/>

    <connection from="e0" to="e1" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="2" toLane="2" via=":n1_0_2" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1" via=":n2_0_1" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="2" toLane="2" via=":n2_0_2" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="1" toLane="1" via=":n3_0_1" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="2" toLane="2" via=":n3_0_2" dir="s" state="M"/>

    <connection from=":n1_0" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="e1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n2_0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="e2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="e2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n3_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="e3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0" to="e3" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
