<connections>
    <connection from="inflow_highway" to="left" fromLane="0" toLane="0"/>
    <connection from="left" to="center" fromLane="0" toLane="0"/>
    <connection from="inflow_merge" to="bottom" fromLane="0" toLane="0"/>
    <connection from="bottom" to="center" fromLane="0" toLane="0"/>
</connections>
