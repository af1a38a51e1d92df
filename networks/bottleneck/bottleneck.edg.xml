<edges>
    <edge id="1" from="n0" to="n1" priority="1" numLanes="4" speed="23.0"/>
    <edge id="2" from="n1" to="n2" priority="1" numLanes="4" speed="23.0"/>
    <edge id="3" from="n2" to="n3" priority="1" numLanes="4" speed="23.0"/>
    <edge id="4" from="n3" to="n4" priority="1" numLanes="2" speed="23.0"/>
    <edge id="5" from="n4" to="n5" priority="1" numLanes="1" speed="23.0"/>
</edges>
