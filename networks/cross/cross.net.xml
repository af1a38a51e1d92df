<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:01:58.025946+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="cross.nod.xml"/>
        <edge-files value="cross.edg.xml"/>
        <connection-files value="cross.con.xml"/>
    </input>

    <output>
        <output-file value="cross.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-60.00,-60.00,60.00,60.00" origBoundary="-60.00,-60.00,60.00,60.00" projParameter="!"/>

    <edge id=":bottom_0" function="internal">
        <lane id=":bottom_0_0" index="0" speed="30.00" length="0.23" shape="-0.00,-30.11 0.00,-29.89"/>
    </edge>
    <edge id=":centre_0" function="internal">
        <lane id=":centre_0_0" index="0" speed="30.00" length="11.20" shape="5.60,0.00 -5.60,0.00"/>
    </edge>
    <edge id=":centre_1" function="internal">
        <lane id=":centre_1_0" index="0" speed="30.00" length="11.20" shape="0.00,-5.60 0.00,5.60"/>
    </edge>
    <edge id=":left_0" function="internal">
        <lane id=":left_0_0" index="0" speed="30.00" length="0.23" shape="-29.89,0.00 -30.11,-0.00"/>
    </edge>
    <edge id=":right_0" function="internal">
        <lane id=":right_0_0" index="0" speed="30.00" length="0.23" shape="30.11,0.00 29.89,0.00"/>
    </edge>
    <edge id=":top_0" function="internal">
        <lane id=":top_0_0" index="0" speed="30.00" length="0.23" shape="0.00,29.89 0.00,30.11"/>
    </edge>

    <edge id="bottom_centre" from="bottom" to="centre" priority="78" spreadType="center">
        <lane id="bottom_centre_0" index="0" speed="30.00" length="24.29" shape="0.00,-29.89 0.00,-5.60"/>
    </edge>
    <edge id="centre_left" from="centre" to="left" priority="46" spreadType="center">
        <lane id="centre_left_0" index="0" speed="30.00" length="24.29" shape="-5.60,0.00 -29.89,0.00"/>
    </edge>
    <edge id="centre_top" from="centre" to="top" priority="78" spreadType="center">
        <lane id="centre_top_0" index="0" speed="30.00" length="24.29" shape="0.00,5.60 0.00,29.89"/>
    </edge>
    <edge id="left_bottom" from="left" to="bottom" priority="46" spreadType="center" shape="-30.00,0.00 -32.35,-0.09 -34.69,-0.37 -37.00,-0.83 -39.27,-1.47 -41.48,-2.28 -43.62,-3.27 -45.68,-4.42 -47.63,-5.73 -49.48,-7.19 -51.21,-8.79 -52.81,-10.52 -54.27,-12.37 -55.58,-14.32 -56.73,-16.38 -57.72,-18.52 -58.53,-20.73 -59.17,-23.00 -59.63,-25.31 -59.91,-27.65 -60.00,-30.00 -59.91,-32.35 -59.63,-34.69 -59.17,-37.00 -58.53,-39.27 -57.72,-41.48 -56.73,-43.62 -55.58,-45.68 -54.27,-47.63 -52.81,-49.48 -51.21,-51.21 -49.48,-52.81 -47.63,-54.27 -45.68,-55.58 -43.62,-56.73 -41.48,-57.72 -39.27,-58.53 -37.00,-59.17 -34.69,-59.63 -32.35,-59.91 -30.00,-60.00 -27.65,-59.91 -25.31,-59.63 -23.00,-59.17 -20.73,-58.53 -18.52,-57.72 -16.38,-56.73 -14.32,-55.58 -12.37,-54.27 -10.52,-52.81 -8.79,-51.21 -7.19,-49.48 -5.73,-47.63 -4.42,-45.68 -3.27,-43.62 -2.28,-41.48 -1.47,-39.27 -0.83,-37.00 -0.37,-34.69 -0.09,-32.35 0.00,-30.00">
        <lane id="left_bottom_0" index="0" speed="30.00" length="141.11" shape="-30.11,-0.00 -32.35,-0.09 -34.69,-0.37 -37.00,-0.83 -39.27,-1.47 -41.48,-2.28 -43.62,-3.27 -45.68,-4.42 -47.63,-5.73 -49.48,-7.19 -51.21,-8.79 -52.81,-10.52 -54.27,-12.37 -55.58,-14.32 -56.73,-16.38 -57.72,-18.52 -58.53,-20.73 -59.17,-23.00 -59.63,-25.31 -59.91,-27.65 -60.00,-30.00 -59.91,-32.35 -59.63,-34.69 -59.17,-37.00 -58.53,-39.27 -57.72,-41.48 -56.73,-43.62 -55.58,-45.68 -54.27,-47.63 -52.81,-49.48 -51.21,-51.21 -49.48,-52.81 -47.63,-54.27 -45.68,-55.58 -43.62,-56.73 -41.48,-57.72 -39.27,-58.53 -37.00,-59.17 -34.69,-59.63 -32.35,-59.91 -30.00,-60.00 -27.65,-59.91 -25.31,-59.63 -23.00,-59.17 -20.73,-58.53 -18.52,-57.72 -16.38,-56.73 -14.32,-55.58 -12.37,-54.27 -10.52,-52.81 -8.79,-51.21 -7.19,-49.48 -5.73,-47.63 -4.42,-45.68 -3.27,-43.62 -2.28,-41.48 -1.47,-39.27 -0.83,-37.00 -0.37,-34.69 -0.09,-32.35 -0.00,-30.11"/>
    </edge>
    <edge id="right_centre" from="right" to="centre" priority="46" spreadType="center">
        <lane id="right_centre_0" index="0" speed="30.00" length="24.29" shape="29.89,0.00 5.60,0.00"/>
    </edge>
    <edge id="top_right" from="top" to="right" priority="78" spreadType="center" shape="0.00,30.00 0.09,32.35 0.37,34.69 0.83,37.00 1.47,39.27 2.28,41.48 3.27,43.62 4.42,45.68 5.73,47.63 7.19,49.48 8.79,51.21 10.52,52.81 12.37,54.27 14.32,55.58 16.38,56.73 18.52,57.72 20.73,58.53 23.00,59.17 25.31,59.63 27.65,59.91 30.00,60.00 32.35,59.91 34.69,59.63 37.00,59.17 39.27,58.53 41.48,57.72 43.62,56.73 45.68,55.58 47.63,54.27 49.48,52.81 51.21,51.21 52.81,49.48 54.27,47.63 55.58,45.68 56.73,43.62 57.72,41.48 58.53,39.27 59.17,37.00 59.63,34.69 59.91,32.35 60.00,30.00 59.91,27.65 59.63,25.31 59.17,23.00 58.53,20.73 57.72,18.52 56.73,16.38 55.58,14.32 54.27,12.37 52.81,10.52 51.21,8.79 49.48,7.19 47.63,5.73 45.68,4.42 43.62,3.27 41.48,2.28 39.27,1.47 37.00,0.83 34.69,0.37 32.35,0.09 30.00,0.00">
        <lane id="top_right_0" index="0" speed="30.00" length="141.11" shape="0.00,30.11 0.09,32.35 0.37,34.69 0.83,37.00 1.47,39.27 2.28,41.48 3.27,43.62 4.42,45.68 5.73,47.63 7.19,49.48 8.79,51.21 10.52,52.81 12.37,54.27 14.32,55.58 16.38,56.73 18.52,57.72 20.73,58.53 23.00,59.17 25.31,59.63 27.65,59.91 30.00,60.00 32.35,59.91 34.69,59.63 37.00,59.17 39.27,58.53 41.48,57.72 43.62,56.73 45.68,55.58 47.63,54.27 49.48,52.81 51.21,51.21 52.81,49.48 54.27,47.63 55.58,45.68 56.73,43.62 57.72,41.48 58.53,39.27 59.17,37.00 59.63,34.69 59.91,32.35 60.00,30.00 59.91,27.65 59.63,25.31 59.17,23.00 58.53,20.73 57.72,18.52 56.73,16.38 55.58,14.32 54.27,12.37 52.81,10.52 51.21,8.79 49.48,7.19 47.63,5.73 45.68,4.42 43.62,3.27 41.48,2.28 39.27,1.47 37.00,0.83 34.69,0.37 32.35,0.09 30.11,0.00"/>
    </edge>

    <junction id="bottom" type="priority" x="0.00" y="-30.00" incLanes="left_bottom_0" intLanes=":bottom_0_0" shape="-1.60,-29.89 1.60,-29.89 1.59,-30.17 -1.60,-30.05">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="centre" type="priority" x="0.00" y="0.00" incLanes="right_centre_0 bottom_centre_0" intLanes=":centre_0_0 :centre_1_0" shape="-1.60,5.60 1.60,5.60 5.60,1.60 5.60,-1.60 1.60,-5.60 -1.60,-5.60 -5.60,-1.60 -5.60,1.60">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="left" type="priority" x="-30.00" y="0.00" incLanes="centre_left_0" intLanes=":left_0_0" shape="-29.89,1.60 -29.89,-1.60 -30.05,-1.60 -30.17,1.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right" type="priority" x="30.00" y="0.00" incLanes="top_right_0" intLanes=":right_0_0" shape="30.05,1.60 30.17,-1.59 29.89,-1.60 29.89,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top" type="priority" x="0.00" y="30.00" incLanes="centre_top_0" intLanes=":top_0_0" shape="-1.59,30.17 1.60,30.05 1.60,29.89 -1.60,29.89">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="bottom_centre" to="centre_top" fromLane="0" toLane="0" via=":centre_1_0" dir="s" state="M"/>
    <connection from="centre_left" to="left_bottom" fromLane="0" toLane="0" via=":left_0_0" dir="s" state="M"/>
    <connection from="centre_top" to="top_right" fromLane="0" toLane="0" via=":top_0_0" dir="s" state="M"/>
    <connection from="left_bottom" to="bottom_centre" fromLane="0" toLane="0" via=":bottom_0_0" dir="s" state="M"/>
    <connection from="right_centre" to="centre_left" fromLane="0" toLane="0" via=":centre_0_0" dir="s" state="m"/>
    <connection from="top_right" to="right_centre" fromLane="0" toLane="0" via=":right_0_0" dir="s" state="M"/>

    <connection from=":bottom_0" to="bottom_centre" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_0" to="centre_left" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_1" to="centre_top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left_0" to="left_bottom" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right_0" to="right_centre" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top_0" to="top_right" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
