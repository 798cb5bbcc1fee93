<?xml version="1.0" encoding="UTF-8"?>
<!-- Two lanes, 130 km/h; grades from the nodes' z (see README.md). -->
<edges>
    <edge id="g0" from="h0" to="h1" numLanes="2" speed="36.11"/>
    <edge id="g1" from="h1" to="h2" numLanes="2" speed="36.11"/>
    <edge id="g2" from="h2" to="h3" numLanes="2" speed="36.11"/>
    <edge id="g3" from="h3" to="h4" numLanes="2" speed="36.11"/>
    <edge id="g4" from="h4" to="h5" numLanes="2" speed="36.11"/>
    <edge id="g5" from="h5" to="h6" numLanes="2" speed="36.11"/>
    <edge id="g6" from="h6" to="h7" numLanes="2" speed="36.11"/>
    <edge id="g7" from="h7" to="h8" numLanes="2" speed="36.11"/>
    <edge id="g8" from="h8" to="h9" numLanes="2" speed="36.11"/>
    <edge id="g9" from="h9" to="h10" numLanes="2" speed="36.11"/>
    <edge id="g10" from="h10" to="h11" numLanes="2" speed="36.11"/>
    <edge id="g11" from="h11" to="h12" numLanes="2" speed="36.11"/>
</edges>
