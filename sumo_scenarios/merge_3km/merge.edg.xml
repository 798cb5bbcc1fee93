<?xml version="1.0" encoding="UTF-8"?>
<!-- Main road m0..m5: 3 lanes, 36.1 m/s. Lane 0 (rightmost) = platoon lane, passenger + truck only.
     m3 has a 4th (leftmost) lane: the acceleration lane of the on-ramp, which merges into lane 2 at m4.
     The on-ramp enters from the LEFT so that ramp traffic never has to cross the platoon lane.
     m3 is drawn 3.2 m (one lane width) to the left so that its lanes 0-2 line up with m2/m4. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="m0" from="m0" to="m1" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="m1" from="m1" to="m2" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="m2" from="m2" to="m3" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="m3" from="m3" to="m4" priority="10" numLanes="4" speed="36.1" shape="1500.0,3.2 2000.0,3.2">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="m4" from="m4" to="m5" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="m5" from="m5" to="m6" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="ramp" from="r0" to="m3" priority="5" numLanes="1" speed="25.0" disallow="passenger truck"/>
</edges>
