<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T13:48:25.284791+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bottleneck.nod.xml"/>
        <edge-files value="bottleneck.edg.xml"/>
        <connection-files value="bottleneck.con.xml"/>
    </input>

    <output>
        <output-file value="bottleneck.net.xml.new"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,985.00,0.00" origBoundary="0.00,0.00,985.00,0.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="23.00" length="0.10" shape="100.00,-11.20 100.00,-11.20"/>
        <lane id=":n1_0_1" index="1" speed="23.00" length="0.10" shape="100.00,-8.00 100.00,-8.00"/>
        <lane id=":n1_0_2" index="2" speed="23.00" length="0.10" shape="100.00,-4.80 100.00,-4.80"/>
        <lane id=":n1_0_3" index="3" speed="23.00" length="0.10" shape="100.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="23.00" length="0.10" shape="410.00,-11.20 410.00,-11.20"/>
        <lane id=":n2_0_1" index="1" speed="23.00" length="0.10" shape="410.00,-8.00 410.00,-8.00"/>
        <lane id=":n2_0_2" index="2" speed="23.00" length="0.10" shape="410.00,-4.80 410.00,-4.80"/>
        <lane id=":n2_0_3" index="3" speed="23.00" length="0.10" shape="410.00,-1.60 410.00,-1.60"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="23.00" length="9.12" shape="546.00,-11.20 548.69,-10.20 550.00,-8.00 551.31,-5.80 554.00,-4.80"/>
        <lane id=":n3_0_1" index="1" speed="23.00" length="9.12" shape="546.00,-8.00 548.46,-7.50 550.00,-6.40 551.54,-5.30 554.00,-4.80"/>
        <lane id=":n3_0_2" index="2" speed="23.00" length="9.12" shape="546.00,-4.80 548.46,-4.30 550.00,-3.20 551.54,-2.10 554.00,-1.60"/>
        <lane id=":n3_0_3" index="3" speed="23.00" length="9.12" shape="546.00,-1.60 554.00,-1.60"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="23.00" length="8.40" shape="826.00,-4.80 828.46,-4.30 830.00,-3.20 831.54,-2.10 834.00,-1.60"/>
        <lane id=":n4_0_1" index="1" speed="23.00" length="8.40" shape="826.00,-1.60 834.00,-1.60"/>
    </edge>

    <edge id="1" from="n0" to="n1" priority="1">
        <lane id="1_0" index="0" speed="23.00" length="100.00" shape="0.00,-11.20 100.00,-11.20"/>
        <lane id="1_1" index="1" speed="23.00" length="100.00" shape="0.00,-8.00 100.00,-8.00"/>
        <lane id="1_2" index="2" speed="23.00" length="100.00" shape="0.00,-4.80 100.00,-4.80"/>
        <lane id="1_3" index="3" speed="23.00" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="2" from="n1" to="n2" priority="1">
        <lane id="2_0" index="0" speed="23.00" length="310.00" shape="100.00,-11.20 410.00,-11.20"/>
        <lane id="2_1" index="1" speed="23.00" length="310.00" shape="100.00,-8.00 410.00,-8.00"/>
        <lane id="2_2" index="2" speed="23.00" length="310.00" shape="100.00,-4.80 410.00,-4.80"/>
        <lane id="2_3" index="3" speed="23.00" length="310.00" shape="100.00,-1.60 410.00,-1.60"/>
    </edge>
    <edge id="3" from="n2" to="n3" priority="1">
        <lane id="3_0" index="0" speed="23.00" length="136.00" shape="410.00,-11.20 546.00,-11.20"/>
        <lane id="3_1" index="1" speed="23.00" length="136.00" shape="410.00,-8.00 546.00,-8.00"/>
        <lane id="3_2" index="2" speed="23.00" length="136.00" shape="410.00,-4.80 546.00,-4.80"/>
        <lane id="3_3" index="3" speed="23.00" length="136.00" shape="410.00,-1.60 546.00,-1.60"/>
    </edge>
    <edge id="4" from="n3" to="n4" priority="1">
        <lane id="4_0" index="0" speed="23.00" length="272.00" shape="554.00,-4.80 826.00,-4.80"/>
        <lane id="4_1" index="1" speed="23.00" length="272.00" shape="554.00,-1.60 826.00,-1.60"/>
    </edge>
    <edge id="5" from="n4" to="n5" priority="1">
        <lane id="5_0" index="0" speed="23.00" length="151.00" shape="834.00,-1.60 985.00,-1.60"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-12.80"/>
    <junction id="n1" type="priority" x="100.00" y="0.00" incLanes="1_0 1_1 1_2 1_3" intLanes=":n1_0_0 :n1_0_1 :n1_0_2 :n1_0_3" shape="100.00,0.00 100.00,-12.80 100.00,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="410.00" y="0.00" incLanes="2_0 2_1 2_2 2_3" intLanes=":n2_0_0 :n2_0_1 :n2_0_2 :n2_0_3" shape="410.00,0.00 410.00,-12.80 410.00,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n3" type="zipper" x="550.00" y="0.00" incLanes="3_0 3_1 3_2 3_3" intLanes=":n3_0_0 :n3_0_1 :n3_0_2 :n3_0_3" shape="554.00,0.00 554.00,-6.40 546.00,-12.80 546.00,0.00">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0100" foes="0100" cont="0"/>
    </junction>
    <junction id="n4" type="zipper" x="830.00" y="0.00" incLanes="4_0 4_1" intLanes=":n4_0_0 :n4_0_1" shape="834.00,0.00 834.00,-3.20 826.00,-6.40 826.00,0.00">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n5" type="dead_end" x="985.00" y="0.00" incLanes="5_0" intLanes="" shape="985.00,-3.20 985.00,0.00"/>

    <connection from="1" to="2" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="1" to="2" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="M"/>
    <connection from="1" to="2" fromLane="2" toLane="2" via=":n1_0_2" dir="s" state="M"/>
    <connection from="1" to="2" fromLane="3" toLane="3" via=":n1_0_3" dir="s" state="M"/>
    <connection from="2" to="3" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="2" to="3" fromLane="1" toLane="1" via=":n2_0_1" dir="s" state="M"/>
    <connection from="2" to="3" fromLane="2" toLane="2" via=":n2_0_2" dir="s" state="M"/>
    <connection from="2" to="3" fromLane="3" toLane="3" via=":n2_0_3" dir="s" state="M"/>
    <connection from="3" to="4" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="Z"/>
    <connection from="3" to="4" fromLane="1" toLane="0" via=":n3_0_1" dir="s" state="Z"/>
    <connection from="3" to="4" fromLane="2" toLane="1" via=":n3_0_2" dir="s" state="Z"/>
    <connection from="3" to="4" fromLane="3" toLane="1" via=":n3_0_3" dir="s" state="Z"/>
    <connection from="4" to="5" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="Z"/>
    <connection from="4" to="5" fromLane="1" toLane="0" via=":n4_0_1" dir="s" state="Z"/>

    <connection from=":n1_0" to="2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n1_0" to="2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":n2_0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n2_0" to="3" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":n3_0" to="4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="4" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="4" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0" to="4" fromLane="3" toLane="1" dir="s" state="M"/>
    <connection from=":n4_0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="5" fromLane="1" toLane="0" dir="s" state="M"/>

</net>
