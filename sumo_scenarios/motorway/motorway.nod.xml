<?xml version="1.0" encoding="UTF-8"?>
<!-- Motorway test scenario: main line nodes along x, ramp ends 1.2 km before or after the junction, 25 m to the right. -->
<nodes>
    <node id="A0" x="0" y="0"/>
    <node id="A1" x="2000" y="0"/>
    <node id="A2" x="2300" y="0"/>
    <node id="A3" x="5000" y="0"/>
    <node id="A4" x="6500" y="0"/>
    <node id="A5" x="9500" y="0"/>
    <node id="A6" x="11500" y="0"/>
    <node id="A7" x="11800" y="0"/>
    <node id="A8" x="17000" y="0"/>
    <node id="R1" x="800" y="-25"/>
    <node id="R2" x="5300" y="-25"/>
    <node id="X1" x="10700" y="-25"/>
    <node id="R3" x="10300" y="-25"/>
</nodes>
