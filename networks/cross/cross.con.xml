<connections>
    <connection from="bottom_centre" to="centre_top" fromLane="0" toLane="0"/>
    <connection from="centre_top" to="top_right" fromLane="0" toLane="0"/>
    <connection from="top_right" to="right_centre" fromLane="0" toLane="0"/>
    <connection from="right_centre" to="centre_left" fromLane="0" toLane="0"/>
    <connection from="centre_left" to="left_bottom" fromLane="0" toLane="0"/>
    <connection from="left_bottom" to="bottom_centre" fromLane="0" toLane="0"/>
</connections>
