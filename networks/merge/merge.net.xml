<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T20:53:01.302892+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge.nod.xml"/>
        <edge-files value="merge.edg.xml"/>
        <connection-files value="merge.con.xml"/>
    </input>

    <output>
        <output-file value="merge.net.xml.new"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-100.00,-141.42,600.00,0.00" origBoundary="-100.00,-141.42,600.00,0.00" projParameter="!"/>

    <edge id=":bottom_0" function="internal">
        <lane id=":bottom_0_0" index="0" speed="30.00" length="0.10" shape="429.29,-70.71 429.29,-70.71"/>
    </edge>
    <edge id=":center_0" function="internal">
        <lane id=":center_0_0" index="0" speed="9.11" length="7.49" shape="496.10,-3.90 497.95,-2.20 499.60,-0.98 501.06,-0.24 502.32,0.00"/>
    </edge>
    <edge id=":center_1" function="internal">
        <lane id=":center_1_0" index="0" speed="30.00" length="7.84" shape="494.48,0.00 502.32,0.00"/>
    </edge>
    <edge id=":left_0" function="internal">
        <lane id=":left_0_0" index="0" speed="30.00" length="0.10" shape="0.00,0.00 0.00,0.00"/>
    </edge>

    <edge id="bottom" from="bottom" to="center" priority="1" spreadType="center">
        <lane id="bottom_0" index="0" speed="30.00" length="94.48" shape="429.29,-70.71 496.10,-3.90"/>
    </edge>
    <edge id="center" from="center" to="right" priority="2" spreadType="center">
        <lane id="center_0" index="0" speed="30.00" length="97.68" shape="502.32,0.00 600.00,0.00"/>
    </edge>
    <edge id="inflow_highway" from="inflow_highway" to="left" priority="2" spreadType="center">
        <lane id="inflow_highway_0" index="0" speed="30.00" length="100.00" shape="-100.00,0.00 0.00,0.00"/>
    </edge>
    <edge id="inflow_merge" from="inflow_merge" to="bottom" priority="1" spreadType="center">
        <lane id="inflow_merge_0" index="0" speed="30.00" length="100.00" shape="358.58,-141.42 429.29,-70.71"/>
    </edge>
    <edge id="left" from="left" to="center" priority="2" spreadType="center">
        <lane id="left_0" index="0" speed="30.00" length="494.48" shape="0.00,0.00 494.48,0.00"/>
    </edge>

    <junction id="bottom" type="priority" x="429.29" y="-70.71" incLanes="inflow_merge_0" intLanes=":bottom_0_0" shape="428.16,-69.58 430.42,-71.84 428.16,-69.58">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="center" type="priority" x="500.00" y="0.00" incLanes="bottom_0 left_0" intLanes=":center_0_0 :center_1_0" shape="502.32,1.60 502.32,-1.60 497.23,-5.03 494.97,-2.77 494.48,-1.60 494.48,1.60">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="inflow_highway" type="dead_end" x="-100.00" y="0.00" incLanes="" intLanes="" shape="-100.00,1.60 -100.00,-1.60"/>
    <junction id="inflow_merge" type="dead_end" x="358.58" y="-141.42" incLanes="" intLanes="" shape="357.45,-140.29 359.71,-142.55"/>
    <junction id="left" type="priority" x="0.00" y="0.00" incLanes="inflow_highway_0" intLanes=":left_0_0" shape="0.00,1.60 0.00,-1.60 0.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right" type="dead_end" x="600.00" y="0.00" incLanes="center_0" intLanes="" shape="600.00,-1.60 600.00,1.60"/>

    <connection from="bottom" to="center" fromLane="0" toLane="0" via=":center_0_0" dir="r" state="m"/>
    <connection from="inflow_highway" to="left" fromLane="0" toLane="0" via=":left_0_0" dir="s" state="M"/>
    <connection from="inflow_merge" to="bottom" fromLane="0" toLane="0" via=":bottom_0_0" dir="s" state="M"/>
    <connection from="left" to="center" fromLane="0" toLane="0" via=":center_1_0" dir="s" state="M"/>

    <connection from=":bottom_0" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":center_0" to="center" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":center_1" to="center" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left_0" to="left" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
