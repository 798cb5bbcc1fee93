<?xml version="1.0" encoding="UTF-8"?>
<!-- 3 km straight main road (6 edges x 500 m) with a left-hand on-ramp joining at m3.
     Build: see README.md -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="m0" x="0.0"    y="0.0" type="priority"/>
    <node id="m1" x="500.0"  y="0.0" type="priority"/>
    <node id="m2" x="1000.0" y="0.0" type="priority"/>
    <node id="m3" x="1500.0" y="0.0" type="priority"/>
    <node id="m4" x="2000.0" y="0.0" type="priority"/>
    <node id="m5" x="2500.0" y="0.0" type="priority"/>
    <node id="m6" x="3000.0" y="0.0" type="priority"/>
    <node id="r0" x="1100.0" y="80.0" type="priority"/>
</nodes>
