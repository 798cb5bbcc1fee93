<?xml version="1.0" encoding="UTF-8"?>
<!-- Explicit lane connections: through lanes keep their index, the ramp feeds the
     acceleration lane m3_3, which ends at m4 by merging into m4_2. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="m2" to="m3" fromLane="0" toLane="0"/>
    <connection from="m2" to="m3" fromLane="1" toLane="1"/>
    <connection from="m2" to="m3" fromLane="2" toLane="2"/>
    <connection from="ramp" to="m3" fromLane="0" toLane="3"/>
    <connection from="m3" to="m4" fromLane="0" toLane="0"/>
    <connection from="m3" to="m4" fromLane="1" toLane="1"/>
    <connection from="m3" to="m4" fromLane="2" toLane="2"/>
    <connection from="m3" to="m4" fromLane="3" toLane="2"/>
</connections>
