<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane connections, written out so that every merge, drop and diverge is explicit. -->
<connections>
    <!-- A1: on-ramp r1 becomes the acceleration lane m2_0; the main lanes shift up by one. -->
    <connection from="m1" to="m2" fromLane="0" toLane="1"/>
    <connection from="m1" to="m2" fromLane="1" toLane="2"/>
    <connection from="m1" to="m2" fromLane="2" toLane="3"/>
    <connection from="r1" to="m2" fromLane="0" toLane="0"/>
    <!-- A2: the acceleration lane m2_0 ends; ramp traffic must have merged into m2_1. -->
    <connection from="m2" to="m3" fromLane="1" toLane="0"/>
    <connection from="m2" to="m3" fromLane="2" toLane="1"/>
    <connection from="m2" to="m3" fromLane="3" toLane="2"/>
    <!-- A3: lane drop, the right lane m3_0 ends. -->
    <connection from="m3" to="m4" fromLane="1" toLane="0"/>
    <connection from="m3" to="m4" fromLane="2" toLane="1"/>
    <!-- A4: on-ramp r2 adds a lane on the right that continues to the exit. -->
    <connection from="m4" to="m5" fromLane="0" toLane="1"/>
    <connection from="m4" to="m5" fromLane="1" toLane="2"/>
    <connection from="r2" to="m5" fromLane="0" toLane="0"/>
    <!-- A5: the right lane becomes the exit x1. -->
    <connection from="m5" to="x1" fromLane="0" toLane="0"/>
    <connection from="m5" to="m6" fromLane="1" toLane="0"/>
    <connection from="m5" to="m6" fromLane="2" toLane="1"/>
    <!-- A6: on-ramp r3 becomes the acceleration lane m7_0. -->
    <connection from="m6" to="m7" fromLane="0" toLane="1"/>
    <connection from="m6" to="m7" fromLane="1" toLane="2"/>
    <connection from="r3" to="m7" fromLane="0" toLane="0"/>
    <!-- A7: the acceleration lane m7_0 ends. -->
    <connection from="m7" to="m8" fromLane="1" toLane="0"/>
    <connection from="m7" to="m8" fromLane="2" toLane="1"/>
</connections>
