<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T13:38:20.271955+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
        <connection-files value="roundabout.con.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml.new"/>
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

    <location netOffset="0.00,0.00" convBoundary="-85.00,-18.00,14.99,85.00" origBoundary="-85.00,-18.00,14.99,85.00" projParameter="!"/>

    <edge id=":a_0" function="internal">
        <lane id=":a_0_0" index="0" speed="8.00" length="12.55" shape="-10.99,-17.15 1.55,-16.52"/>
    </edge>
    <edge id=":a_1" function="internal">
        <lane id=":a_1_0" index="0" speed="8.00" length="13.09" shape="-10.62,-12.76 -7.89,-14.66 -4.95,-15.93 -1.81,-16.55 1.55,-16.52"/>
    </edge>
    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="8.00" length="7.65" shape="10.39,12.94 8.76,14.46 7.90,15.74 7.30,17.22 6.45,19.34"/>
    </edge>
    <edge id=":b_1" function="internal">
        <lane id=":b_1_0" index="0" speed="8.00" length="7.95" shape="10.39,12.94 8.56,14.40 7.17,15.27 5.63,15.80 3.34,16.26"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="8.00" length="7.68" shape="-6.45,19.34 -7.29,17.21 -7.89,15.71 -8.76,14.42 -10.41,12.93"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" speed="8.00" length="7.96" shape="-3.34,16.26 -5.63,15.79 -7.16,15.24 -8.55,14.37 -10.41,12.93"/>
    </edge>
    <edge id=":d_0" function="internal">
        <lane id=":d_0_0" index="0" speed="8.00" length="7.22" shape="-16.38,2.74 -16.89,0.71 -17.59,-0.57 -18.61,-1.69 -20.11,-3.24"/>
    </edge>
    <edge id=":d_1" function="internal">
        <lane id=":d_1_0" index="0" speed="8.00" length="7.51" shape="-16.38,2.74 -16.74,0.55 -16.81,-0.99 -16.56,-2.50 -15.94,-4.63"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" speed="8.00" length="3.64" shape="-1.60,32.17 -1.61,31.10 -1.70,30.36 -1.92,29.65 -2.34,28.66"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" speed="8.00" length="3.64" shape="2.34,28.66 1.92,29.65 1.70,30.36 1.61,31.10 1.60,32.17"/>
    </edge>
    <edge id=":g_0" function="internal">
        <lane id=":g_0_0" index="0" speed="7.07" length="4.51" shape="-29.12,-13.15 -29.97,-13.93 -30.92,-14.49 -31.97,-14.85 -33.11,-14.98"/>
    </edge>
    <edge id=":g_1" function="internal">
        <lane id=":g_1_0" index="0" speed="8.00" length="4.81" shape="-33.02,-18.18 -28.22,-18.01"/>
    </edge>

    <edge id="bottom" from="d" to="a" priority="2" shape="-15.00,0.00 -14.99,-0.60 -14.95,-1.21 -14.89,-1.81 -14.81,-2.41 -14.70,-3.00 -14.56,-3.59 -14.41,-4.17 -14.23,-4.75 -14.03,-5.32 -13.80,-5.88 -13.55,-6.43 -13.28,-6.97 -12.99,-7.50 -12.68,-8.02 -12.34,-8.52 -11.99,-9.01 -11.62,-9.49 -11.23,-9.95 -10.82,-10.39 -10.39,-10.82 -9.95,-11.23 -9.49,-11.62 -9.01,-11.99 -8.52,-12.34 -8.02,-12.68 -7.50,-12.99 -6.97,-13.28 -6.43,-13.55 -5.88,-13.80 -5.32,-14.03 -4.75,-14.23 -4.17,-14.41 -3.59,-14.56 -3.00,-14.70 -2.41,-14.81 -1.81,-14.89 -1.21,-14.95 -0.60,-14.99 0.00,-15.00">
        <lane id="bottom_0" index="0" speed="8.00" length="9.86" shape="-15.94,-4.63 -15.75,-5.25 -15.53,-5.89 -15.27,-6.52 -14.99,-7.12 -14.70,-7.71 -14.38,-8.29 -14.03,-8.88 -13.65,-9.43 -13.27,-9.96 -12.86,-10.50 -12.43,-11.01 -11.97,-11.50 -11.50,-11.97 -11.01,-12.43 -10.62,-12.76"/>
    </edge>
    <edge id="inflow_0" from="f" to="e" priority="1">
        <lane id="inflow_0_0" index="0" speed="8.00" length="52.83" shape="-1.60,85.00 -1.60,32.17"/>
    </edge>
    <edge id="inflow_1" from="h" to="g" priority="1">
        <lane id="inflow_1_0" index="0" speed="8.00" length="51.95" shape="-84.96,-19.60 -33.02,-18.18"/>
    </edge>
    <edge id="left" from="c" to="d" priority="2" shape="-7.50,12.99 -7.85,12.78 -8.19,12.57 -8.52,12.34 -8.85,12.11 -9.17,11.87 -9.49,11.62 -9.80,11.36 -10.10,11.09 -10.39,10.82 -10.68,10.54 -10.96,10.24 -11.23,9.95 -11.49,9.64 -11.75,9.33 -11.99,9.01 -12.23,8.69 -12.46,8.35 -12.68,8.02 -12.89,7.67 -13.09,7.32 -13.28,6.97 -13.46,6.61 -13.64,6.25 -13.80,5.88 -13.95,5.51 -14.10,5.13 -14.23,4.75 -14.35,4.37 -14.46,3.98 -14.56,3.59 -14.66,3.20 -14.74,2.80 -14.81,2.41 -14.87,2.01 -14.91,1.61 -14.95,1.21 -14.98,0.81 -14.99,0.40 -15.00,0.00">
        <lane id="left_0" index="0" speed="8.00" length="12.07" shape="-10.41,12.93 -10.50,12.86 -10.85,12.57 -11.18,12.27 -11.49,11.98 -11.82,11.66 -12.13,11.33 -12.43,11.01 -12.72,10.67 -13.00,10.32 -13.27,9.97 -13.53,9.62 -13.79,9.24 -14.03,8.88 -14.27,8.48 -14.49,8.10 -14.70,7.71 -14.89,7.33 -15.09,6.93 -15.28,6.50 -15.44,6.10 -15.60,5.68 -15.75,5.25 -15.88,4.83 -16.00,4.40 -16.11,3.99 -16.22,3.56 -16.31,3.10 -16.38,2.74"/>
    </edge>
    <edge id="merge_in_0" from="e" to="c" priority="1">
        <lane id="merge_in_0_0" index="0" speed="8.00" length="10.18" shape="-2.34,28.66 -6.45,19.34"/>
    </edge>
    <edge id="merge_in_1" from="g" to="a" priority="1">
        <lane id="merge_in_1_0" index="0" speed="8.00" length="17.25" shape="-28.22,-18.01 -10.99,-17.15"/>
    </edge>
    <edge id="merge_out_0" from="b" to="e" priority="1">
        <lane id="merge_out_0_0" index="0" speed="8.00" length="10.18" shape="6.45,19.34 2.34,28.66"/>
    </edge>
    <edge id="merge_out_1" from="d" to="g" priority="1">
        <lane id="merge_out_1_0" index="0" speed="8.00" length="13.40" shape="-20.11,-3.24 -29.12,-13.15"/>
    </edge>
    <edge id="outflow_0" from="e" to="f" priority="1">
        <lane id="outflow_0_0" index="0" speed="8.00" length="52.83" shape="1.60,32.17 1.60,85.00"/>
    </edge>
    <edge id="outflow_1" from="g" to="h" priority="1">
        <lane id="outflow_1_0" index="0" speed="8.00" length="51.95" shape="-33.11,-14.98 -85.04,-16.40"/>
    </edge>
    <edge id="right" from="a" to="b" priority="2" shape="0.00,-15.00 1.01,-14.97 2.01,-14.87 3.00,-14.70 3.98,-14.46 4.94,-14.16 5.88,-13.80 6.79,-13.37 7.67,-12.89 8.52,-12.34 9.33,-11.75 10.10,-11.09 10.82,-10.39 11.49,-9.64 12.11,-8.85 12.68,-8.02 13.19,-7.15 13.64,-6.25 14.03,-5.32 14.35,-4.37 14.61,-3.39 14.81,-2.41 14.93,-1.41 14.99,-0.40 14.99,0.60 14.91,1.61 14.77,2.60 14.56,3.59 14.29,4.56 13.95,5.51 13.55,6.43 13.09,7.32 12.57,8.19 11.99,9.01 11.36,9.80 10.68,10.54 9.95,11.23 9.17,11.87 8.35,12.46 7.50,12.99">
        <lane id="right_0" index="0" speed="8.00" length="39.36" shape="1.55,-16.52 2.23,-16.46 3.33,-16.27 4.41,-16.00 5.47,-15.67 6.51,-15.27 7.52,-14.80 8.49,-14.26 9.43,-13.66 10.32,-13.00 11.18,-12.27 11.98,-11.50 12.72,-10.67 13.40,-9.80 14.03,-8.88 14.60,-7.91 15.09,-6.92 15.53,-5.89 15.88,-4.83 16.17,-3.76 16.39,-2.67 16.52,-1.55 16.59,-0.45 16.59,0.66 16.50,1.78 16.35,2.88 16.11,3.97 15.81,5.04 15.44,6.10 15.00,7.12 14.49,8.10 13.91,9.06 13.27,9.97 12.58,10.84 11.82,11.66 11.01,12.43 10.39,12.94"/>
    </edge>
    <edge id="top" from="b" to="c" priority="2" shape="7.50,12.99 7.15,13.19 6.79,13.37 6.43,13.55 6.06,13.72 5.69,13.88 5.32,14.03 4.94,14.16 4.56,14.29 4.17,14.41 3.78,14.51 3.39,14.61 3.00,14.70 2.60,14.77 2.21,14.84 1.81,14.89 1.41,14.93 1.01,14.97 0.60,14.99 0.20,15.00 -0.20,15.00 -0.60,14.99 -1.01,14.97 -1.41,14.93 -1.81,14.89 -2.21,14.84 -2.60,14.77 -3.00,14.70 -3.39,14.61 -3.78,14.51 -4.17,14.41 -4.56,14.29 -4.94,14.16 -5.32,14.03 -5.69,13.88 -6.06,13.72 -6.43,13.55 -6.79,13.37 -7.15,13.19 -7.50,12.99">
        <lane id="top_0" index="0" speed="8.00" length="6.72" shape="3.34,16.26 2.88,16.35 2.45,16.42 1.99,16.48 1.57,16.52 1.13,16.57 0.66,16.59 0.22,16.60 -0.22,16.60 -0.66,16.59 -1.13,16.57 -1.57,16.52 -1.99,16.48 -2.45,16.42 -2.88,16.35 -3.34,16.26"/>
    </edge>

    <junction id="a" type="priority" x="0.00" y="-15.00" incLanes="merge_in_1_0 bottom_0" intLanes=":a_0_0 :a_1_0" shape="1.50,-14.92 1.60,-18.13 -10.91,-18.75 -11.07,-15.55 -10.81,-14.63 -10.42,-10.79">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="b" type="priority" x="7.50" y="12.99" incLanes="right_0" intLanes=":b_0_0 :b_1_0" shape="11.25,14.30 9.54,11.57 2.51,14.79 4.15,17.72 4.99,18.69 7.91,19.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="-7.50" y="12.99" incLanes="merge_in_0_0 top_0" intLanes=":c_0_0 :c_1_0" shape="-7.91,19.98 -4.99,18.69 -4.15,17.72 -2.51,14.79 -9.58,11.54 -11.24,14.31">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="d" type="priority" x="-15.00" y="0.00" incLanes="left_0" intLanes=":d_0_0 :d_1_0" shape="-17.99,2.78 -14.76,2.70 -14.28,-4.59 -17.59,-4.67 -18.92,-4.32 -21.29,-2.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="e" type="priority" x="0.00" y="30.00" incLanes="inflow_0_0 merge_out_0_0" intLanes=":e_0_0 :e_1_0" shape="-3.20,32.17 3.20,32.17 3.81,29.30 0.88,28.01 -0.88,28.01 -3.81,29.30">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="f" type="dead_end" x="0.00" y="85.00" incLanes="outflow_0_0" intLanes="" shape="0.00,85.00 3.20,85.00 0.00,85.00"/>
    <junction id="g" type="priority" x="-30.00" y="-16.50" incLanes="merge_out_1_0 inflow_1_0" intLanes=":g_0_0 :g_1_0" shape="-30.30,-12.08 -27.94,-14.23 -28.30,-16.41 -28.14,-19.61 -32.98,-19.78 -33.15,-13.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h" type="dead_end" x="-85.00" y="-18.00" incLanes="outflow_1_0" intLanes="" shape="-85.00,-18.00 -85.09,-14.80 -85.00,-18.00"/>

    <connection from="bottom" to="right" fromLane="0" toLane="0" via=":a_1_0" dir="s" state="M"/>
    <connection from="inflow_0" to="merge_in_0" fromLane="0" toLane="0" via=":e_0_0" dir="s" state="M"/>
    <connection from="inflow_1" to="merge_in_1" fromLane="0" toLane="0" via=":g_1_0" dir="s" state="M"/>
    <connection from="left" to="merge_out_1" fromLane="0" toLane="0" via=":d_0_0" dir="R" state="M"/>
    <connection from="left" to="bottom" fromLane="0" toLane="0" via=":d_1_0" dir="s" state="M"/>
    <connection from="merge_in_0" to="left" fromLane="0" toLane="0" via=":c_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="merge_in_1" to="right" fromLane="0" toLane="0" via=":a_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="merge_out_0" to="outflow_0" fromLane="0" toLane="0" via=":e_1_0" dir="s" state="M"/>
    <connection from="merge_out_1" to="outflow_1" fromLane="0" toLane="0" via=":g_0_0" dir="r" state="M"/>
    <connection from="right" to="merge_out_0" fromLane="0" toLane="0" via=":b_0_0" dir="R" state="M"/>
    <connection from="right" to="top" fromLane="0" toLane="0" via=":b_1_0" dir="s" state="M"/>
    <connection from="top" to="left" fromLane="0" toLane="0" via=":c_1_0" dir="s" state="M"/>

    <connection from=":a_0" to="right" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a_1" to="right" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_0" to="merge_out_0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":b_1" to="top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_0" to="left" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_1" to="left" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d_0" to="merge_out_1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":d_1" to="bottom" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_0" to="merge_in_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_1" to="outflow_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g_0" to="outflow_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g_1" to="merge_in_1" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="a b c d" edges="bottom left right top"/>

</net>
