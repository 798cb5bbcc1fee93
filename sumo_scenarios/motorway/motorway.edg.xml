<?xml version="1.0" encoding="UTF-8"?>
<!-- Main line m1..m8 (lane counts change: on-ramp acceleration lanes, a lane drop, a lane gain,
     an exit), on-ramps r1..r3 and the off-ramp x1. Every lane admits every vehicle class. -->
<edges>
    <edge id="m1" from="A0" to="A1" numLanes="3" speed="36.11"/>
    <edge id="m2" from="A1" to="A2" numLanes="4" speed="36.11"/>
    <edge id="m3" from="A2" to="A3" numLanes="3" speed="36.11"/>
    <edge id="m4" from="A3" to="A4" numLanes="2" speed="36.11"/>
    <edge id="m5" from="A4" to="A5" numLanes="3" speed="36.11"/>
    <edge id="m6" from="A5" to="A6" numLanes="2" speed="36.11"/>
    <edge id="m7" from="A6" to="A7" numLanes="3" speed="36.11"/>
    <edge id="m8" from="A7" to="A8" numLanes="2" speed="36.11"/>
    <edge id="r1" from="R1" to="A1" numLanes="1" speed="22.22"/>
    <edge id="r2" from="R2" to="A4" numLanes="1" speed="22.22"/>
    <edge id="x1" from="A5" to="X1" numLanes="1" speed="22.22"/>
    <edge id="r3" from="R3" to="A6" numLanes="1" speed="22.22"/>
</edges>
