<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight 16 km highway, 5 nodes 4 km apart (x axis). Build: see README.md -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="0.0"     y="0.0" type="priority"/>
    <node id="n1" x="4000.0"  y="0.0" type="priority"/>
    <node id="n2" x="8000.0"  y="0.0" type="priority"/>
    <node id="n3" x="12000.0" y="0.0" type="priority"/>
    <node id="n4" x="16000.0" y="0.0" type="priority"/>
</nodes>
