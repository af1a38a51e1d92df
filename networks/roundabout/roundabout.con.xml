<connections>
    <connection from="bottom" to="right" fromLane="0" toLane="0"/>
    <connection from="merge_in_1" to="right" fromLane="0" toLane="0"/>
    <connection from="right" to="top" fromLane="0" toLane="0"/>
    <connection from="right" to="merge_out_0" fromLane="0" toLane="0"/>
    <connection from="top" to="left" fromLane="0" toLane="0"/>
    <connection from="merge_in_0" to="left" fromLane="0" toLane="0"/>
    <connection from="left" to="bottom" fromLane="0" toLane="0"/>
    <connection from="left" to="merge_out_1" fromLane="0" toLane="0"/>
    <connection from="inflow_0" to="merge_in_0" fromLane="0" toLane="0"/>
    <connection from="merge_out_0" to="outflow_0" fromLane="0" toLane="0"/>
    <connection from="inflow_1" to="merge_in_1" fromLane="0" toLane="0"/>
    <connection from="merge_out_1" to="outflow_1" fromLane="0" toLane="0"/>
</connections>
