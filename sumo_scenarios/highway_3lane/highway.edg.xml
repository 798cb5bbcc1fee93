<?xml version="1.0" encoding="UTF-8"?>
<!-- Three-lane highway, 4 edges x 4 km, speed limit 36.1 m/s (130 km/h).
     Lane 0 (rightmost) is the platoon lane: only vClass passenger (HDV) and truck (platoon).
     Lanes 1-2 allow all vClasses. Background traffic uses private / delivery / trailer,
     which lane 0 disallows, so background vehicles can never cut into the platoon. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="e0" from="n0" to="n1" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="e2" from="n2" to="n3" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
    <edge id="e3" from="n3" to="n4" priority="10" numLanes="3" speed="36.1">
        <lane index="0" allow="passenger truck"/>
    </edge>
</edges>
