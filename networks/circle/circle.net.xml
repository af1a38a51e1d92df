<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:01:57.730413+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="circle.nod.xml"/>
        <edge-files value="circle.edg.xml"/>
        <connection-files value="circle.con.xml"/>
    </input>

    <output>
        <output-file value="circle.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-41.38,-41.38,41.38,41.38" origBoundary="-41.38,-41.38,41.38,41.38" projParameter="!"/>

    <edge id="ring0" from="n0" to="n1" priority="-1" spreadType="center" length="65.00" shape="41.38,0.00 41.29,2.71 41.03,5.40 40.58,8.07 39.97,10.71 39.18,13.30 38.23,15.84 37.11,18.30 35.84,20.69 34.41,22.99 32.83,25.19 31.11,27.28 29.26,29.26 27.28,31.11 25.19,32.83 22.99,34.41 20.69,35.84 18.30,37.11 15.84,38.23 13.30,39.18 10.71,39.97 8.07,40.58 5.40,41.03 2.71,41.29 0.00,41.38">
        <lane id="ring0_0" index="0" speed="30.00" length="65.00" shape="41.38,0.00 41.29,2.71 41.03,5.40 40.58,8.07 39.97,10.71 39.18,13.30 38.23,15.84 37.11,18.30 35.84,20.69 34.41,22.99 32.83,25.19 31.11,27.28 29.26,29.26 27.28,31.11 25.19,32.83 22.99,34.41 20.69,35.84 18.30,37.11 15.84,38.23 13.30,39.18 10.71,39.97 8.07,40.58 5.40,41.03 2.71,41.29 0.00,41.38"/>
    </edge>
    <edge id="ring1" from="n1" to="n2" priority="-1" spreadType="center" length="65.00" shape="0.00,41.38 -2.71,41.29 -5.40,41.03 -8.07,40.58 -10.71,39.97 -13.30,39.18 -15.84,38.23 -18.30,37.11 -20.69,35.84 -22.99,34.41 -25.19,32.83 -27.28,31.11 -29.26,29.26 -31.11,27.28 -32.83,25.19 -34.41,22.99 -35.84,20.69 -37.11,18.30 -38.23,15.84 -39.18,13.30 -39.97,10.71 -40.58,8.07 -41.03,5.40 -41.29,2.71 -41.38,0.00">
        <lane id="ring1_0" index="0" speed="30.00" length="65.00" shape="0.00,41.38 -2.71,41.29 -5.40,41.03 -8.07,40.58 -10.71,39.97 -13.30,39.18 -15.84,38.23 -18.30,37.11 -20.69,35.84 -22.99,34.41 -25.19,32.83 -27.28,31.11 -29.26,29.26 -31.11,27.28 -32.83,25.19 -34.41,22.99 -35.84,20.69 -37.11,18.30 -38.23,15.84 -39.18,13.30 -39.97,10.71 -40.58,8.07 -41.03,5.40 -41.29,2.71 -41.38,0.00"/>
    </edge>
    <edge id="ring2" from="n2" to="n3" priority="-1" spreadType="center" length="65.00" shape="-41.38,0.00 -41.29,-2.71 -41.03,-5.40 -40.58,-8.07 -39.97,-10.71 -39.18,-13.30 -38.23,-15.84 -37.11,-18.30 -35.84,-20.69 -34.41,-22.99 -32.83,-25.19 -31.11,-27.28 -29.26,-29.26 -27.28,-31.11 -25.19,-32.83 -22.99,-34.41 -20.69,-35.84 -18.30,-37.11 -15.84,-38.23 -13.30,-39.18 -10.71,-39.97 -8.07,-40.58 -5.40,-41.03 -2.71,-41.29 0.00,-41.38">
        <lane id="ring2_0" index="0" speed="30.00" length="65.00" shape="-41.38,0.00 -41.29,-2.71 -41.03,-5.40 -40.58,-8.07 -39.97,-10.71 -39.18,-13.30 -38.23,-15.84 -37.11,-18.30 -35.84,-20.69 -34.41,-22.99 -32.83,-25.19 -31.11,-27.28 -29.26,-29.26 -27.28,-31.11 -25.19,-32.83 -22.99,-34.41 -20.69,-35.84 -18.30,-37.11 -15.84,-38.23 -13.30,-39.18 -10.71,-39.97 -8.07,-40.58 -5.40,-41.03 -2.71,-41.29 0.00,-41.38"/>
    </edge>
    <edge id="ring3" from="n3" to="n0" priority="-1" spreadType="center" length="65.00" shape="0.00,-41.38 2.71,-41.29 5.40,-41.03 8.07,-40.58 10.71,-39.97 13.30,-39.18 15.84,-38.23 18.30,-37.11 20.69,-35.84 22.99,-34.41 25.19,-32.83 27.28,-31.11 29.26,-29.26 31.11,-27.28 32.83,-25.19 34.41,-22.99 35.84,-20.69 37.11,-18.30 38.23,-15.84 39.18,-13.30 39.97,-10.71 40.58,-8.07 41.03,-5.40 41.29,-2.71 41.38,0.00">
        <lane id="ring3_0" index="0" speed="30.00" length="65.00" shape="0.00,-41.38 2.71,-41.29 5.40,-41.03 8.07,-40.58 10.71,-39.97 13.30,-39.18 15.84,-38.23 18.30,-37.11 20.69,-35.84 22.99,-34.41 25.19,-32.83 27.28,-31.11 29.26,-29.26 31.11,-27.28 32.83,-25.19 34.41,-22.99 35.84,-20.69 37.11,-18.30 38.23,-15.84 39.18,-13.30 39.97,-10.71 40.58,-8.07 41.03,-5.40 41.29,-2.71 41.38,0.00"/>
    </edge>

    <junction id="n0" type="priority" x="41.38" y="0.00" incLanes="ring3_0" intLanes="" shape="42.98,-0.11 39.78,0.00 42.98,0.11">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n1" type="priority" x="0.00" y="41.38" incLanes="ring0_0" intLanes="" shape="0.11,42.98 -0.00,39.78 -0.11,42.98">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n2" type="priority" x="-41.38" y="0.00" incLanes="ring1_0" intLanes="" shape="-42.98,0.11 -39.78,-0.00 -42.98,-0.11">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n3" type="priority" x="0.00" y="-41.38" incLanes="ring2_0" intLanes="" shape="-0.00,-39.78 0.11,-42.98 -0.11,-42.98">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="ring0" to="ring1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ring1" to="ring2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ring2" to="ring3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ring3" to="ring0" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
