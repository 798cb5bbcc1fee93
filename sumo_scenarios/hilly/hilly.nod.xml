<?xml version="1.0" encoding="UTF-8"?>
<!-- Hilly road: nodes along x with elevation z; the grade between them is constant. -->
<nodes>
    <node id="h0" x="0" y="0" z="100"/>
    <node id="h1" x="2000" y="0" z="100"/>
    <node id="h2" x="3500" y="0" z="145"/>
    <node id="h3" x="4500" y="0" z="145"/>
    <node id="h4" x="6000" y="0" z="100"/>
    <node id="h5" x="7000" y="0" z="100"/>
    <node id="h6" x="8000" y="0" z="140"/>
    <node id="h7" x="8500" y="0" z="140"/>
    <node id="h8" x="10500" y="0" z="90"/>
    <node id="h9" x="11500" y="0" z="90"/>
    <node id="h10" x="12500" y="0" z="120"/>
    <node id="h11" x="13500" y="0" z="90"/>
    <node id="h12" x="18000" y="0" z="90"/>
</nodes>
