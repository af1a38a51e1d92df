<edges>
    <edge id="inflow_highway" from="inflow_highway" to="left" priority="2" numLanes="1" speed="30.0" spreadType="center"/>
    <edge id="left" from="left" to="center" priority="2" numLanes="1" speed="30.0" spreadType="center"/>
    <edge id="center" from="center" to="right" priority="2" numLanes="1" speed="30.0" spreadType="center"/>
    <edge id="inflow_merge" from="inflow_merge" to="bottom" priority="1" numLanes="1" speed="30.0" spreadType="center"/>
    <edge id="bottom" from="bottom" to="center" priority="1" numLanes="1" speed="30.0" spreadType="center"/>
</edges>
