<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T18:18:53.489524+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="udssc-priority.nod.xml"/>
        <edge-files value="udssc-priority.edg.xml"/>
        <connection-files value="udssc-priority.con.xml"/>
    </input>

    <output>
        <output-file value="udssc-priority.net.xml.new"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="12.00,16.00,226.39,230.00" origBoundary="12.00,16.00,226.40,230.00" projParameter="!"/>

    <edge id=":n_b1_0" function="internal">
        <lane id=":n_b1_0_0" index="0" speed="15.00" length="7.62" shape="21.20,159.84 21.20,152.23"/>
        <lane id=":n_b1_0_1" index="1" speed="15.00" length="7.62" shape="24.40,159.84 24.40,152.23"/>
    </edge>
    <edge id=":n_b1_2" function="internal">
        <lane id=":n_b1_2_0" index="0" speed="6.92" length="2.77" shape="24.40,159.84 25.04,157.15"/>
    </edge>
    <edge id=":n_b1_6" function="internal">
        <lane id=":n_b1_6_0" index="0" speed="6.92" length="11.75" shape="25.04,157.15 25.10,156.89 27.22,155.72 30.74,156.34 35.67,158.75"/>
    </edge>
    <edge id=":n_b1_3" function="internal">
        <lane id=":n_b1_3_0" index="0" speed="8.03" length="8.51" shape="30.80,152.23 31.10,154.01 32.02,155.69 33.54,157.27 35.67,158.75"/>
    </edge>
    <edge id=":n_b1_4" function="internal">
        <lane id=":n_b1_4_0" index="0" speed="15.00" length="7.62" shape="30.80,152.23 30.80,159.84"/>
        <lane id=":n_b1_4_1" index="1" speed="15.00" length="7.62" shape="27.60,152.23 27.60,159.84"/>
    </edge>
    <edge id=":n_b2_0" function="internal">
        <lane id=":n_b2_0_0" index="0" speed="15.00" length="8.40" shape="24.40,172.00 23.90,169.54 22.80,168.00 21.70,166.46 21.20,164.00"/>
        <lane id=":n_b2_0_1" index="1" speed="15.00" length="8.40" shape="24.40,172.00 24.40,164.00"/>
    </edge>
    <edge id=":n_b2_2" function="internal">
        <lane id=":n_b2_2_0" index="0" speed="15.00" length="8.40" shape="30.80,164.00 30.30,166.46 29.20,168.00 28.10,169.54 27.60,172.00"/>
        <lane id=":n_b2_2_1" index="1" speed="15.00" length="8.40" shape="27.60,164.00 27.60,172.00"/>
    </edge>
    <edge id=":n_b3_0" function="internal">
        <lane id=":n_b3_0_0" index="0" speed="15.00" length="0.10" shape="117.20,150.00 117.20,150.00"/>
        <lane id=":n_b3_0_1" index="1" speed="15.00" length="0.10" shape="120.40,150.00 120.40,150.00"/>
    </edge>
    <edge id=":n_b3_2" function="internal">
        <lane id=":n_b3_2_0" index="0" speed="15.00" length="0.10" shape="126.80,150.00 126.80,150.00"/>
        <lane id=":n_b3_2_1" index="1" speed="15.00" length="0.10" shape="123.60,150.00 123.60,150.00"/>
    </edge>
    <edge id=":n_b4_0" function="internal">
        <lane id=":n_b4_0_0" index="0" speed="15.00" length="8.40" shape="120.40,172.00 119.90,169.54 118.80,168.00 117.70,166.46 117.20,164.00"/>
        <lane id=":n_b4_0_1" index="1" speed="15.00" length="8.40" shape="120.40,172.00 120.40,164.00"/>
    </edge>
    <edge id=":n_b4_2" function="internal">
        <lane id=":n_b4_2_0" index="0" speed="15.00" length="8.40" shape="126.80,164.00 126.30,166.46 125.20,168.00 124.10,169.54 123.60,172.00"/>
        <lane id=":n_b4_2_1" index="1" speed="15.00" length="8.40" shape="123.60,164.00 123.60,172.00"/>
    </edge>
    <edge id=":n_b5_0" function="internal">
        <lane id=":n_b5_0_0" index="0" speed="15.00" length="0.10" shape="164.00,114.80 164.00,114.80"/>
        <lane id=":n_b5_0_1" index="1" speed="15.00" length="0.10" shape="164.00,111.60 164.00,111.60"/>
    </edge>
    <edge id=":n_b5_2" function="internal">
        <lane id=":n_b5_2_0" index="0" speed="15.00" length="0.10" shape="164.00,105.20 164.00,105.20"/>
        <lane id=":n_b5_2_1" index="1" speed="15.00" length="0.10" shape="164.00,108.40 164.00,108.40"/>
    </edge>
    <edge id=":n_b6_0" function="internal">
        <lane id=":n_b6_0_0" index="0" speed="15.00" length="8.40" shape="186.00,111.60 183.54,112.10 182.00,113.20 180.46,114.30 178.00,114.80"/>
        <lane id=":n_b6_0_1" index="1" speed="15.00" length="8.40" shape="186.00,111.60 178.00,111.60"/>
    </edge>
    <edge id=":n_b6_2" function="internal">
        <lane id=":n_b6_2_0" index="0" speed="15.00" length="8.40" shape="178.00,105.20 180.46,105.70 182.00,106.80 183.54,107.90 186.00,108.40"/>
        <lane id=":n_b6_2_1" index="1" speed="15.00" length="8.40" shape="178.00,108.40 186.00,108.40"/>
    </edge>
    <edge id=":n_i1_0" function="internal">
        <lane id=":n_i1_0_0" index="0" speed="15.00" length="20.80" shape="21.20,120.40 21.20,99.60"/>
        <lane id=":n_i1_0_1" index="1" speed="15.00" length="20.80" shape="24.40,120.40 24.40,99.60"/>
    </edge>
    <edge id=":n_i1_2" function="internal">
        <lane id=":n_i1_2_0" index="0" speed="9.26" length="5.01" shape="24.40,120.40 25.11,115.44"/>
    </edge>
    <edge id=":n_i1_8" function="internal">
        <lane id=":n_i1_8_0" index="0" speed="9.26" length="14.34" shape="25.11,115.44 25.15,115.15 27.40,111.40 31.15,109.15 36.40,108.40"/>
    </edge>
    <edge id=":n_i1_3" function="internal">
        <lane id=":n_i1_3_0" index="0" speed="6.51" length="9.03" shape="36.40,114.80 33.95,115.15 32.20,116.20 31.15,117.95 30.80,120.40"/>
    </edge>
    <edge id=":n_i1_4" function="internal">
        <lane id=":n_i1_4_0" index="0" speed="9.26" length="19.35" shape="36.40,111.60 31.15,110.85 27.40,108.60 25.15,104.85 24.40,99.60"/>
    </edge>
    <edge id=":n_i1_5" function="internal">
        <lane id=":n_i1_5_0" index="0" speed="6.51" length="9.03" shape="30.80,99.60 31.15,102.05 32.20,103.80 33.95,104.85 36.40,105.20"/>
    </edge>
    <edge id=":n_i1_6" function="internal">
        <lane id=":n_i1_6_0" index="0" speed="15.00" length="20.80" shape="30.80,99.60 30.80,120.40"/>
        <lane id=":n_i1_6_1" index="1" speed="15.00" length="20.80" shape="27.60,99.60 27.60,120.40"/>
    </edge>
    <edge id=":n_i2_0" function="internal">
        <lane id=":n_i2_0_0" index="0" speed="15.00" length="14.40" shape="24.40,203.20 24.40,188.80"/>
    </edge>
    <edge id=":n_i2_1" function="internal">
        <lane id=":n_i2_1_0" index="0" speed="8.00" length="4.07" shape="24.40,203.20 24.95,199.35 25.04,199.20"/>
    </edge>
    <edge id=":n_i2_6" function="internal">
        <lane id=":n_i2_6_0" index="0" speed="8.00" length="10.13" shape="25.04,199.20 26.60,196.60 29.35,194.95 33.20,194.40"/>
    </edge>
    <edge id=":n_i2_2" function="internal">
        <lane id=":n_i2_2_0" index="0" speed="6.51" length="9.03" shape="33.20,197.60 30.75,197.95 29.00,199.00 27.95,200.75 27.60,203.20"/>
    </edge>
    <edge id=":n_i2_3" function="internal">
        <lane id=":n_i2_3_0" index="0" speed="8.00" length="14.19" shape="33.20,197.60 29.35,197.05 26.60,195.40 24.95,192.65 24.40,188.80"/>
    </edge>
    <edge id=":n_i2_4" function="internal">
        <lane id=":n_i2_4_0" index="0" speed="6.51" length="9.03" shape="27.60,188.80 27.95,191.25 29.00,193.00 30.75,194.05 33.20,194.40"/>
    </edge>
    <edge id=":n_i2_5" function="internal">
        <lane id=":n_i2_5_0" index="0" speed="15.00" length="14.40" shape="27.60,188.80 27.60,203.20"/>
    </edge>
    <edge id=":n_i3_0" function="internal">
        <lane id=":n_i3_0_0" index="0" speed="6.51" length="9.03" shape="117.20,120.40 116.85,117.95 115.80,116.20 114.05,115.15 111.60,114.80"/>
    </edge>
    <edge id=":n_i3_1" function="internal">
        <lane id=":n_i3_1_0" index="0" speed="15.00" length="20.80" shape="117.20,120.40 117.20,99.60"/>
        <lane id=":n_i3_1_1" index="1" speed="15.00" length="20.80" shape="120.40,120.40 120.40,99.60"/>
    </edge>
    <edge id=":n_i3_3" function="internal">
        <lane id=":n_i3_3_0" index="0" speed="9.26" length="5.01" shape="120.40,120.40 121.11,115.44"/>
    </edge>
    <edge id=":n_i3_16" function="internal">
        <lane id=":n_i3_16_0" index="0" speed="9.26" length="14.34" shape="121.11,115.44 121.15,115.15 123.40,111.40 127.15,109.15 132.40,108.40"/>
    </edge>
    <edge id=":n_i3_4" function="internal">
        <lane id=":n_i3_4_0" index="0" speed="6.51" length="9.03" shape="132.40,114.80 129.95,115.15 128.20,116.20 127.15,117.95 126.80,120.40"/>
    </edge>
    <edge id=":n_i3_5" function="internal">
        <lane id=":n_i3_5_0" index="0" speed="15.00" length="20.80" shape="132.40,114.80 111.60,114.80"/>
        <lane id=":n_i3_5_1" index="1" speed="15.00" length="20.80" shape="132.40,111.60 111.60,111.60"/>
    </edge>
    <edge id=":n_i3_7" function="internal">
        <lane id=":n_i3_7_0" index="0" speed="9.26" length="19.35" shape="132.40,111.60 127.15,110.85 123.40,108.60 121.15,104.85 120.40,99.60"/>
    </edge>
    <edge id=":n_i3_8" function="internal">
        <lane id=":n_i3_8_0" index="0" speed="6.51" length="9.03" shape="126.80,99.60 127.15,102.05 128.20,103.80 129.95,104.85 132.40,105.20"/>
    </edge>
    <edge id=":n_i3_9" function="internal">
        <lane id=":n_i3_9_0" index="0" speed="15.00" length="20.80" shape="126.80,99.60 126.80,120.40"/>
        <lane id=":n_i3_9_1" index="1" speed="15.00" length="20.80" shape="123.60,99.60 123.60,120.40"/>
    </edge>
    <edge id=":n_i3_11" function="internal">
        <lane id=":n_i3_11_0" index="0" speed="9.26" length="5.01" shape="123.60,99.60 122.89,104.56"/>
    </edge>
    <edge id=":n_i3_17" function="internal">
        <lane id=":n_i3_17_0" index="0" speed="9.26" length="14.34" shape="122.89,104.56 122.85,104.85 120.60,108.60 116.85,110.85 111.60,111.60"/>
    </edge>
    <edge id=":n_i3_12" function="internal">
        <lane id=":n_i3_12_0" index="0" speed="6.51" length="9.03" shape="111.60,105.20 114.05,104.85 115.80,103.80 116.85,102.05 117.20,99.60"/>
    </edge>
    <edge id=":n_i3_13" function="internal">
        <lane id=":n_i3_13_0" index="0" speed="15.00" length="20.80" shape="111.60,105.20 132.40,105.20"/>
        <lane id=":n_i3_13_1" index="1" speed="15.00" length="20.80" shape="111.60,108.40 132.40,108.40"/>
    </edge>
    <edge id=":n_i3_15" function="internal">
        <lane id=":n_i3_15_0" index="0" speed="9.26" length="19.35" shape="111.60,108.40 116.85,109.15 120.60,111.40 122.85,115.15 123.60,120.40"/>
    </edge>
    <edge id=":n_i4_0" function="internal">
        <lane id=":n_i4_0_0" index="0" speed="6.51" length="9.03" shape="120.40,203.20 120.05,200.75 119.00,199.00 117.25,197.95 114.80,197.60"/>
    </edge>
    <edge id=":n_i4_1" function="internal">
        <lane id=":n_i4_1_0" index="0" speed="15.00" length="14.40" shape="120.40,203.20 120.40,188.80"/>
    </edge>
    <edge id=":n_i4_2" function="internal">
        <lane id=":n_i4_2_0" index="0" speed="8.00" length="4.07" shape="120.40,203.20 120.95,199.35 121.04,199.20"/>
    </edge>
    <edge id=":n_i4_12" function="internal">
        <lane id=":n_i4_12_0" index="0" speed="8.00" length="10.13" shape="121.04,199.20 122.60,196.60 125.35,194.95 129.20,194.40"/>
    </edge>
    <edge id=":n_i4_3" function="internal">
        <lane id=":n_i4_3_0" index="0" speed="6.51" length="9.03" shape="129.20,197.60 126.75,197.95 125.00,199.00 123.95,200.75 123.60,203.20"/>
    </edge>
    <edge id=":n_i4_4" function="internal">
        <lane id=":n_i4_4_0" index="0" speed="15.00" length="14.40" shape="129.20,197.60 114.80,197.60"/>
    </edge>
    <edge id=":n_i4_5" function="internal">
        <lane id=":n_i4_5_0" index="0" speed="8.00" length="14.19" shape="129.20,197.60 125.35,197.05 122.60,195.40 120.95,192.65 120.40,188.80"/>
    </edge>
    <edge id=":n_i4_6" function="internal">
        <lane id=":n_i4_6_0" index="0" speed="6.51" length="9.03" shape="123.60,188.80 123.95,191.25 125.00,193.00 126.75,194.05 129.20,194.40"/>
    </edge>
    <edge id=":n_i4_7" function="internal">
        <lane id=":n_i4_7_0" index="0" speed="15.00" length="14.40" shape="123.60,188.80 123.60,203.20"/>
    </edge>
    <edge id=":n_i4_8" function="internal">
        <lane id=":n_i4_8_0" index="0" speed="8.00" length="4.07" shape="123.60,188.80 123.05,192.65 122.96,192.80"/>
    </edge>
    <edge id=":n_i4_13" function="internal">
        <lane id=":n_i4_13_0" index="0" speed="8.00" length="10.13" shape="122.96,192.80 121.40,195.40 118.65,197.05 114.80,197.60"/>
    </edge>
    <edge id=":n_i4_9" function="internal">
        <lane id=":n_i4_9_0" index="0" speed="6.51" length="9.03" shape="114.80,194.40 117.25,194.05 119.00,193.00 120.05,191.25 120.40,188.80"/>
    </edge>
    <edge id=":n_i4_10" function="internal">
        <lane id=":n_i4_10_0" index="0" speed="15.00" length="14.40" shape="114.80,194.40 129.20,194.40"/>
    </edge>
    <edge id=":n_i4_11" function="internal">
        <lane id=":n_i4_11_0" index="0" speed="8.00" length="14.19" shape="114.80,194.40 118.65,194.95 121.40,196.60 123.05,199.35 123.60,203.20"/>
    </edge>
    <edge id=":n_i5_0" function="internal">
        <lane id=":n_i5_0_0" index="0" speed="15.00" length="14.40" shape="129.20,231.60 114.80,231.60"/>
    </edge>
    <edge id=":n_i5_1" function="internal">
        <lane id=":n_i5_1_0" index="0" speed="8.00" length="4.07" shape="129.20,231.60 125.35,231.05 125.20,230.96"/>
    </edge>
    <edge id=":n_i5_6" function="internal">
        <lane id=":n_i5_6_0" index="0" speed="8.00" length="10.13" shape="125.20,230.96 122.60,229.40 120.95,226.65 120.40,222.80"/>
    </edge>
    <edge id=":n_i5_2" function="internal">
        <lane id=":n_i5_2_0" index="0" speed="6.51" length="9.03" shape="123.60,222.80 123.95,225.25 125.00,227.00 126.75,228.05 129.20,228.40"/>
    </edge>
    <edge id=":n_i5_3" function="internal">
        <lane id=":n_i5_3_0" index="0" speed="8.00" length="14.19" shape="123.60,222.80 123.05,226.65 121.40,229.40 118.65,231.05 114.80,231.60"/>
    </edge>
    <edge id=":n_i5_4" function="internal">
        <lane id=":n_i5_4_0" index="0" speed="6.51" length="9.03" shape="114.80,228.40 117.25,228.05 119.00,227.00 120.05,225.25 120.40,222.80"/>
    </edge>
    <edge id=":n_i5_5" function="internal">
        <lane id=":n_i5_5_0" index="0" speed="15.00" length="14.40" shape="114.80,228.40 129.20,228.40"/>
    </edge>
    <edge id=":n_i6_0" function="internal">
        <lane id=":n_i6_0_0" index="0" speed="6.51" length="9.03" shape="201.60,117.20 201.25,114.75 200.20,113.00 198.45,111.95 196.00,111.60"/>
    </edge>
    <edge id=":n_i6_1" function="internal">
        <lane id=":n_i6_1_0" index="0" speed="15.00" length="14.40" shape="201.60,117.20 201.60,102.80"/>
    </edge>
    <edge id=":n_i6_2" function="internal">
        <lane id=":n_i6_2_0" index="0" speed="15.00" length="14.40" shape="204.80,102.80 204.80,117.20"/>
    </edge>
    <edge id=":n_i6_3" function="internal">
        <lane id=":n_i6_3_0" index="0" speed="8.00" length="4.07" shape="204.80,102.80 204.25,106.65 204.16,106.80"/>
    </edge>
    <edge id=":n_i6_6" function="internal">
        <lane id=":n_i6_6_0" index="0" speed="8.00" length="10.13" shape="204.16,106.80 202.60,109.40 199.85,111.05 196.00,111.60"/>
    </edge>
    <edge id=":n_i6_4" function="internal">
        <lane id=":n_i6_4_0" index="0" speed="6.51" length="9.03" shape="196.00,108.40 198.45,108.05 200.20,107.00 201.25,105.25 201.60,102.80"/>
    </edge>
    <edge id=":n_i6_5" function="internal">
        <lane id=":n_i6_5_0" index="0" speed="8.00" length="14.19" shape="196.00,108.40 199.85,108.95 202.60,110.60 204.25,113.35 204.80,117.20"/>
    </edge>
    <edge id=":n_i7_0" function="internal">
        <lane id=":n_i7_0_0" index="0" speed="6.58" length="9.26" shape="201.60,157.49 201.25,154.91 200.20,153.07 198.45,151.97 196.00,151.60"/>
    </edge>
    <edge id=":n_i7_1" function="internal">
        <lane id=":n_i7_1_0" index="0" speed="15.00" length="14.69" shape="201.60,157.49 201.60,142.80"/>
    </edge>
    <edge id=":n_i7_2" function="internal">
        <lane id=":n_i7_2_0" index="0" speed="7.01" length="4.44" shape="201.60,157.49 202.45,154.41 203.20,153.42"/>
    </edge>
    <edge id=":n_i7_12" function="internal">
        <lane id=":n_i7_12_0" index="0" speed="7.01" length="8.67" shape="203.20,153.42 204.59,151.59 207.44,149.73 210.40,149.55"/>
    </edge>
    <edge id=":n_i7_3" function="internal">
        <lane id=":n_i7_3_0" index="0" speed="5.84" length="9.14" shape="210.29,152.90 207.89,152.34 206.17,152.92 205.14,154.64 204.80,157.49"/>
    </edge>
    <edge id=":n_i7_4" function="internal">
        <lane id=":n_i7_4_0" index="0" speed="15.00" length="14.45" shape="210.29,152.90 206.81,151.90 203.28,151.54 199.69,151.54 196.00,151.60"/>
    </edge>
    <edge id=":n_i7_5" function="internal">
        <lane id=":n_i7_5_0" index="0" speed="9.43" length="14.16" shape="210.29,152.90 206.49,150.94 203.77,148.60 202.14,145.89 201.60,142.80"/>
    </edge>
    <edge id=":n_i7_6" function="internal">
        <lane id=":n_i7_6_0" index="0" speed="7.49" length="9.46" shape="204.80,142.80 205.15,145.09 206.20,146.98 207.95,148.47 210.40,149.55"/>
    </edge>
    <edge id=":n_i7_7" function="internal">
        <lane id=":n_i7_7_0" index="0" speed="15.00" length="14.69" shape="204.80,142.80 204.80,157.49"/>
    </edge>
    <edge id=":n_i7_8" function="internal">
        <lane id=":n_i7_8_0" index="0" speed="7.80" length="4.07" shape="204.80,142.80 204.01,145.93 203.51,146.61"/>
    </edge>
    <edge id=":n_i7_13" function="internal">
        <lane id=":n_i7_13_0" index="0" speed="7.80" length="9.37" shape="203.51,146.61 201.96,148.76 199.13,150.81 196.00,151.60"/>
    </edge>
    <edge id=":n_i7_9" function="internal">
        <lane id=":n_i7_9_0" index="0" speed="6.51" length="9.03" shape="196.00,148.40 198.45,148.05 200.20,147.00 201.25,145.25 201.60,142.80"/>
    </edge>
    <edge id=":n_i7_10" function="internal">
        <lane id=":n_i7_10_0" index="0" speed="15.00" length="14.51" shape="196.00,148.40 199.69,148.37 203.29,148.41 206.84,148.74 210.40,149.55"/>
    </edge>
    <edge id=":n_i7_11" function="internal">
        <lane id=":n_i7_11_0" index="0" speed="8.06" length="14.42" shape="196.00,148.40 199.85,148.97 202.60,150.67 204.25,153.51 204.80,157.49"/>
    </edge>
    <edge id=":n_i8_0" function="internal">
        <lane id=":n_i8_0_0" index="0" speed="6.51" length="9.03" shape="201.60,203.20 201.25,200.75 200.20,199.00 198.45,197.95 196.00,197.60"/>
    </edge>
    <edge id=":n_i8_1" function="internal">
        <lane id=":n_i8_1_0" index="0" speed="15.00" length="14.40" shape="201.60,203.20 201.60,188.80"/>
    </edge>
    <edge id=":n_i8_2" function="internal">
        <lane id=":n_i8_2_0" index="0" speed="15.00" length="14.40" shape="204.80,188.80 204.80,203.20"/>
    </edge>
    <edge id=":n_i8_3" function="internal">
        <lane id=":n_i8_3_0" index="0" speed="8.00" length="4.07" shape="204.80,188.80 204.25,192.65 204.16,192.80"/>
    </edge>
    <edge id=":n_i8_6" function="internal">
        <lane id=":n_i8_6_0" index="0" speed="8.00" length="10.13" shape="204.16,192.80 202.60,195.40 199.85,197.05 196.00,197.60"/>
    </edge>
    <edge id=":n_i8_4" function="internal">
        <lane id=":n_i8_4_0" index="0" speed="6.51" length="9.03" shape="196.00,194.40 198.45,194.05 200.20,193.00 201.25,191.25 201.60,188.80"/>
    </edge>
    <edge id=":n_i8_5" function="internal">
        <lane id=":n_i8_5_0" index="0" speed="8.00" length="14.19" shape="196.00,194.40 199.85,194.95 202.60,196.60 204.25,199.35 204.80,203.20"/>
    </edge>
    <edge id=":n_i9_0" function="internal">
        <lane id=":n_i9_0_0" index="0" speed="15.00" length="14.50" shape="210.40,230.45 206.84,231.26 203.28,231.59 199.69,231.63 196.00,231.60"/>
    </edge>
    <edge id=":n_i9_1" function="internal">
        <lane id=":n_i9_1_0" index="0" speed="7.38" length="4.35" shape="210.40,230.45 206.55,230.99 206.12,230.81"/>
    </edge>
    <edge id=":n_i9_6" function="internal">
        <lane id=":n_i9_6_0" index="0" speed="7.38" length="10.33" shape="206.12,230.81 203.80,229.85 202.15,227.02 201.60,222.51"/>
    </edge>
    <edge id=":n_i9_2" function="internal">
        <lane id=":n_i9_2_0" index="0" speed="5.84" length="9.14" shape="204.80,222.51 205.14,225.36 206.17,227.08 207.89,227.66 210.29,227.11"/>
    </edge>
    <edge id=":n_i9_3" function="internal">
        <lane id=":n_i9_3_0" index="0" speed="8.06" length="14.42" shape="204.80,222.51 204.25,226.49 202.60,229.33 199.85,231.03 196.00,231.60"/>
    </edge>
    <edge id=":n_i9_4" function="internal">
        <lane id=":n_i9_4_0" index="0" speed="6.58" length="9.26" shape="196.00,228.40 198.45,228.03 200.20,226.93 201.25,225.09 201.60,222.51"/>
    </edge>
    <edge id=":n_i9_5" function="internal">
        <lane id=":n_i9_5_0" index="0" speed="15.00" length="14.45" shape="196.00,228.40 199.69,228.46 203.28,228.46 206.81,228.10 210.29,227.11"/>
    </edge>
    <edge id=":n_m1_b_0" function="internal">
        <lane id=":n_m1_b_0_0" index="0" speed="15.00" length="0.10" shape="73.20,11.20 73.20,11.20"/>
        <lane id=":n_m1_b_0_1" index="1" speed="15.00" length="0.10" shape="73.20,14.40 73.20,14.40"/>
    </edge>
    <edge id=":n_m1_u_0" function="internal">
        <lane id=":n_m1_u_0_0" index="0" speed="10.41" length="17.65" shape="90.67,27.85 88.70,24.78 85.54,22.59 81.17,21.26 75.60,20.80"/>
    </edge>
    <edge id=":n_m1_u_1" function="internal">
        <lane id=":n_m1_u_1_0" index="0" speed="15.00" length="17.54" shape="93.14,20.80 75.60,20.80"/>
        <lane id=":n_m1_u_1_1" index="1" speed="15.00" length="17.54" shape="93.14,17.60 75.60,17.60"/>
    </edge>
    <edge id=":n_m2_0" function="internal">
        <lane id=":n_m2_0_0" index="0" speed="15.00" length="7.62" shape="90.64,114.80 83.02,114.80"/>
        <lane id=":n_m2_0_1" index="1" speed="15.00" length="7.62" shape="90.64,111.60 83.02,111.60"/>
    </edge>
    <edge id=":n_m2_2" function="internal">
        <lane id=":n_m2_2_0" index="0" speed="6.92" length="2.91" shape="90.64,111.60 87.81,110.96"/>
    </edge>
    <edge id=":n_m2_6" function="internal">
        <lane id=":n_m2_6_0" index="0" speed="6.92" length="11.85" shape="87.81,110.96 87.54,110.90 86.33,108.78 87.00,105.26 89.55,100.33"/>
    </edge>
    <edge id=":n_m2_3" function="internal">
        <lane id=":n_m2_3_0" index="0" speed="8.14" length="8.48" shape="83.02,105.20 84.75,104.90 86.41,103.98 88.01,102.46 89.55,100.33"/>
    </edge>
    <edge id=":n_m2_4" function="internal">
        <lane id=":n_m2_4_0" index="0" speed="15.00" length="7.62" shape="83.02,105.20 90.64,105.20"/>
        <lane id=":n_m2_4_1" index="1" speed="15.00" length="7.62" shape="83.02,108.40 90.64,108.40"/>
    </edge>
    <edge id=":n_m3_0" function="internal">
        <lane id=":n_m3_0_0" index="0" speed="15.00" length="13.40" shape="86.74,197.60 73.34,197.60"/>
    </edge>
    <edge id=":n_m3_1" function="internal">
        <lane id=":n_m3_1_0" index="0" speed="12.86" length="13.93" shape="73.87,190.00 76.74,192.11 79.82,193.46 83.14,194.19 86.74,194.40"/>
    </edge>
    <edge id=":n_m3_2" function="internal">
        <lane id=":n_m3_2_0" index="0" speed="6.02" length="12.38" shape="73.87,190.00 76.98,193.32 77.92,195.70 76.71,197.12 73.34,197.60"/>
    </edge>
    <edge id=":n_m3_3" function="internal">
        <lane id=":n_m3_3_0" index="0" speed="15.00" length="13.40" shape="73.34,194.40 86.74,194.40"/>
    </edge>
    <edge id=":n_m4_0" function="internal">
        <lane id=":n_m4_0_0" index="0" speed="10.43" length="18.37" shape="116.41,29.86 114.28,25.90 111.16,23.07 107.08,21.37 102.02,20.80"/>
        <lane id=":n_m4_0_1" index="1" speed="11.81" length="18.37" shape="117.84,25.50 115.02,22.04 111.44,19.57 107.10,18.09 102.02,17.60"/>
    </edge>
    <edge id=":n_m4_2" function="internal">
        <lane id=":n_m4_2_0" index="0" speed="15.00" length="17.03" shape="119.04,20.80 102.02,20.80"/>
        <lane id=":n_m4_2_1" index="1" speed="15.00" length="17.03" shape="119.04,17.60 102.02,17.60"/>
    </edge>
    <edge id=":n_m4_4" function="internal">
        <lane id=":n_m4_4_0" index="0" speed="15.00" length="17.03" shape="102.02,11.20 119.04,11.20"/>
        <lane id=":n_m4_4_1" index="1" speed="15.00" length="17.03" shape="102.02,14.40 119.04,14.40"/>
    </edge>
    <edge id=":n_m5_0" function="internal">
        <lane id=":n_m5_0_0" index="0" speed="15.00" length="14.40" shape="175.20,197.60 160.80,197.60"/>
    </edge>
    <edge id=":n_m5_1" function="internal">
        <lane id=":n_m5_1_0" index="0" speed="8.00" length="4.07" shape="175.20,197.60 171.35,197.05 171.20,196.96"/>
    </edge>
    <edge id=":n_m5_6" function="internal">
        <lane id=":n_m5_6_0" index="0" speed="8.00" length="10.13" shape="171.20,196.96 168.60,195.40 166.95,192.65 166.40,188.80"/>
    </edge>
    <edge id=":n_m5_2" function="internal">
        <lane id=":n_m5_2_0" index="0" speed="6.51" length="9.03" shape="169.60,188.80 169.95,191.25 171.00,193.00 172.75,194.05 175.20,194.40"/>
    </edge>
    <edge id=":n_m5_3" function="internal">
        <lane id=":n_m5_3_0" index="0" speed="8.00" length="14.19" shape="169.60,188.80 169.05,192.65 167.40,195.40 164.65,197.05 160.80,197.60"/>
    </edge>
    <edge id=":n_m5_4" function="internal">
        <lane id=":n_m5_4_0" index="0" speed="6.51" length="9.03" shape="160.80,194.40 163.25,194.05 165.00,193.00 166.05,191.25 166.40,188.80"/>
    </edge>
    <edge id=":n_m5_5" function="internal">
        <lane id=":n_m5_5_0" index="0" speed="15.00" length="14.40" shape="160.80,194.40 175.20,194.40"/>
    </edge>
    <edge id=":n_r1_0" function="internal">
        <lane id=":n_r1_0_0" index="0" speed="15.00" length="16.02" shape="20.80,66.61 20.00,61.99 18.98,58.91 17.35,56.07 14.73,52.14"/>
        <lane id=":n_r1_0_1" index="1" speed="15.00" length="16.02" shape="23.76,64.93 22.80,60.28 21.71,57.19 20.05,54.33 17.39,50.37"/>
    </edge>
    <edge id=":n_r1_2" function="internal">
        <lane id=":n_r1_2_0" index="0" speed="15.00" length="15.49" shape="27.54,61.79 22.94,60.17 19.94,58.54 17.53,56.12 14.73,52.14"/>
        <lane id=":n_r1_2_1" index="1" speed="14.09" length="15.49" shape="28.53,58.74 24.53,57.34 21.92,55.92 19.83,53.82 17.39,50.37"/>
    </edge>
    <edge id=":n_r2_0" function="internal">
        <lane id=":n_r2_0_0" index="0" speed="15.00" length="20.79" shape="34.38,11.25 55.17,11.20"/>
    </edge>
    <edge id=":n_r2_1" function="internal">
        <lane id=":n_r2_1_0" index="0" speed="14.33" length="22.19" shape="34.38,11.25 39.94,11.37 45.14,12.68 49.99,15.20 54.49,18.92"/>
        <lane id=":n_r2_1_1" index="1" speed="12.96" length="22.19" shape="34.46,14.45 40.22,14.60 45.37,16.08 49.91,18.88 53.84,23.00"/>
    </edge>
    <edge id=":n_r3_0" function="internal">
        <lane id=":n_r3_0_0" index="0" speed="15.00" length="8.11" shape="45.76,61.30 38.34,64.59"/>
    </edge>
    <edge id=":n_r3_1" function="internal">
        <lane id=":n_r3_1_0" index="0" speed="15.00" length="8.43" shape="45.76,61.30 43.46,62.19 41.83,62.68 40.16,62.94 37.70,63.14"/>
        <lane id=":n_r3_1_1" index="1" speed="15.00" length="8.43" shape="44.58,58.32 42.23,59.24 40.56,59.74 38.83,59.96 36.31,60.00"/>
    </edge>
    <edge id=":n_r4_0" function="internal">
        <lane id=":n_r4_0_0" index="0" speed="15.00" length="0.30" shape="57.28,52.13 57.10,52.39"/>
        <lane id=":n_r4_0_1" index="1" speed="15.00" length="0.30" shape="54.66,50.29 54.50,50.52"/>
    </edge>
    <edge id=":n_r4_tmp_0" function="internal">
        <lane id=":n_r4_tmp_0_0" index="0" speed="11.00" length="12.53" shape="64.35,25.12 63.33,26.64 62.59,29.16 62.15,32.68 62.00,37.20"/>
        <lane id=":n_r4_tmp_0_1" index="1" speed="12.03" length="15.03" shape="62.08,22.85 60.65,24.83 59.62,27.88 59.01,32.00 58.80,37.20"/>
    </edge>
    <edge id=":n_r4_tmp_2" function="internal">
        <lane id=":n_r4_tmp_2_0" index="0" speed="15.00" length="15.61" shape="56.98,21.85 59.82,25.83 61.32,28.91 61.90,32.30 62.00,37.20"/>
        <lane id=":n_r4_tmp_2_1" index="1" speed="14.55" length="15.61" shape="54.43,23.78 56.91,27.26 58.21,29.95 58.72,32.92 58.80,37.20"/>
    </edge>
    <edge id=":n_r5_0" function="internal">
        <lane id=":n_r5_0_0" index="0" speed="10.59" length="13.11" shape="175.98,40.26 176.45,36.69 176.19,33.43 175.19,30.50 173.45,27.88"/>
    </edge>
    <edge id=":n_r5_1" function="internal">
        <lane id=":n_r5_1_0" index="0" speed="15.00" length="14.09" shape="175.98,40.26 176.98,36.22 178.05,33.52 179.70,31.14 182.46,28.00"/>
        <lane id=":n_r5_1_1" index="1" speed="15.00" length="14.09" shape="179.10,40.97 180.09,36.95 181.16,34.27 182.90,31.96 185.85,29.08"/>
    </edge>
    <edge id=":n_r6_0" function="internal">
        <lane id=":n_r6_0_0" index="0" speed="15.00" length="13.77" shape="198.75,80.18 196.97,77.39 195.07,75.20 192.54,73.17 188.89,70.86"/>
    </edge>
    <edge id=":n_r6_1" function="internal">
        <lane id=":n_r6_1_0" index="0" speed="15.00" length="13.47" shape="202.08,74.78 197.95,74.58 195.13,74.07 192.48,72.93 188.89,70.86"/>
        <lane id=":n_r6_1_1" index="1" speed="15.00" length="13.47" shape="202.23,71.62 198.42,71.24 195.80,70.78 193.37,69.79 190.10,67.85"/>
    </edge>
    <edge id=":n_r7_0" function="internal">
        <lane id=":n_r7_0_0" index="0" speed="15.00" length="18.92" shape="191.50,14.78 209.32,19.48"/>
        <lane id=":n_r7_0_1" index="1" speed="15.00" length="18.92" shape="190.44,17.83 209.20,22.75"/>
    </edge>
    <edge id=":n_r7_2" function="internal">
        <lane id=":n_r7_2_0" index="0" speed="15.00" length="20.85" shape="189.73,22.26 195.10,19.46 199.18,18.15 203.44,18.20 209.32,19.48"/>
        <lane id=":n_r7_2_1" index="1" speed="13.90" length="20.85" shape="189.13,26.38 193.77,23.72 198.67,22.23 203.81,21.91 209.20,22.75"/>
    </edge>
    <edge id=":n_r8_0" function="internal">
        <lane id=":n_r8_0_0" index="0" speed="10.62" length="12.28" shape="214.15,72.56 211.37,74.01 209.10,75.94 207.34,78.37 206.08,81.28"/>
    </edge>
    <edge id=":n_r8_1" function="internal">
        <lane id=":n_r8_1_0" index="0" speed="15.00" length="11.77" shape="214.15,72.56 210.75,73.88 208.32,74.58 205.82,74.82 202.18,74.78"/>
        <lane id=":n_r8_1_1" index="1" speed="14.82" length="11.77" shape="213.19,69.50 210.19,70.91 208.00,71.67 205.71,71.87 202.43,71.64"/>
    </edge>
    <edge id=":n_s1_0" function="internal">
        <lane id=":n_s1_0_0" index="0" speed="15.00" length="1.94" shape="21.20,73.94 21.20,72.00"/>
        <lane id=":n_s1_0_1" index="1" speed="15.00" length="1.94" shape="24.40,73.94 24.40,72.01"/>
    </edge>
    <edge id=":n_s1_2" function="internal">
        <lane id=":n_s1_2_0" index="0" speed="12.35" length="2.03" shape="31.46,72.02 31.21,72.58 31.00,72.96 30.86,73.35 30.80,73.94"/>
        <lane id=":n_s1_2_1" index="1" speed="15.00" length="2.03" shape="28.12,72.02 27.94,72.58 27.77,72.97 27.65,73.36 27.60,73.94"/>
    </edge>
    <edge id=":n_s10_0" function="internal">
        <lane id=":n_s10_0_0" index="0" speed="15.00" length="0.50" shape="223.60,171.94 223.20,171.64"/>
    </edge>
    <edge id=":n_s10_1" function="internal">
        <lane id=":n_s10_1_0" index="0" speed="15.00" length="0.55" shape="226.40,171.57 226.80,171.94"/>
    </edge>
    <edge id=":n_s11_0" function="internal">
        <lane id=":n_s11_0_0" index="0" speed="15.00" length="0.51" shape="226.80,208.26 226.40,208.57"/>
    </edge>
    <edge id=":n_s11_1" function="internal">
        <lane id=":n_s11_1_0" index="0" speed="15.00" length="0.47" shape="223.20,208.50 223.60,208.26"/>
    </edge>
    <edge id=":n_s12_0" function="internal">
        <lane id=":n_s12_0_0" index="0" speed="15.00" length="0.31" shape="24.42,209.37 24.40,209.06"/>
    </edge>
    <edge id=":n_s12_1" function="internal">
        <lane id=":n_s12_1_0" index="0" speed="15.00" length="0.24" shape="27.60,209.06 27.60,209.13 27.61,209.18 27.62,209.23 27.62,209.30"/>
    </edge>
    <edge id=":n_s13_0" function="internal">
        <lane id=":n_s13_0_0" index="0" speed="15.00" length="0.37" shape="47.94,231.60 47.56,231.60"/>
    </edge>
    <edge id=":n_s13_1" function="internal">
        <lane id=":n_s13_1_0" index="0" speed="15.00" length="0.30" shape="47.64,228.40 47.94,228.40"/>
    </edge>
    <edge id=":n_s14_0" function="internal">
        <lane id=":n_s14_0_0" index="0" speed="15.00" length="0.24" shape="190.14,151.60 189.90,151.60"/>
    </edge>
    <edge id=":n_s14_1" function="internal">
        <lane id=":n_s14_1_0" index="0" speed="15.00" length="0.31" shape="189.83,148.40 190.14,148.40"/>
    </edge>
    <edge id=":n_s2_0" function="internal">
        <lane id=":n_s2_0_0" index="0" speed="15.00" length="0.33" shape="46.38,161.08 46.64,161.28"/>
    </edge>
    <edge id=":n_s3_0" function="internal">
        <lane id=":n_s3_0_0" index="0" speed="15.00" length="0.59" shape="68.28,179.07 68.32,179.24 68.39,179.34 68.47,179.44 68.52,179.60"/>
    </edge>
    <edge id=":n_s4_0" function="internal">
        <lane id=":n_s4_0_0" index="0" speed="15.00" length="5.71" shape="92.00,40.15 92.00,34.44"/>
    </edge>
    <edge id=":n_s5_0" function="internal">
        <lane id=":n_s5_0_0" index="0" speed="15.00" length="6.31" shape="92.00,91.56 92.00,85.25"/>
    </edge>
    <edge id=":n_s6_0" function="internal">
        <lane id=":n_s6_0_0" index="0" speed="15.00" length="5.70" shape="117.20,40.18 117.20,34.53"/>
        <lane id=":n_s6_0_1" index="1" speed="15.00" length="5.70" shape="120.40,40.18 120.40,34.45"/>
    </edge>
    <edge id=":n_s6_2" function="internal">
        <lane id=":n_s6_2_0" index="0" speed="15.00" length="5.82" shape="126.80,34.28 126.80,40.18"/>
        <lane id=":n_s6_2_1" index="1" speed="15.00" length="5.82" shape="123.60,34.44 123.60,40.18"/>
    </edge>
    <edge id=":n_s7_l_0" function="internal">
        <lane id=":n_s7_l_0_0" index="0" speed="10.43" length="18.23" shape="141.98,20.80 136.92,21.37 132.84,23.07 129.72,25.90 127.59,29.86"/>
    </edge>
    <edge id=":n_s7_l_1" function="internal">
        <lane id=":n_s7_l_1_0" index="0" speed="15.00" length="17.03" shape="141.98,20.80 124.96,20.80"/>
        <lane id=":n_s7_l_1_1" index="1" speed="15.00" length="17.03" shape="141.98,17.60 124.96,17.60"/>
    </edge>
    <edge id=":n_s7_l_3" function="internal">
        <lane id=":n_s7_l_3_0" index="0" speed="15.00" length="17.03" shape="124.96,11.20 141.98,11.20"/>
        <lane id=":n_s7_l_3_1" index="1" speed="15.00" length="17.03" shape="124.96,14.40 141.98,14.40"/>
    </edge>
    <edge id=":n_s7_r_0" function="internal">
        <lane id=":n_s7_r_0_0" index="0" speed="15.00" length="0.41" shape="156.30,20.77 156.17,20.77 156.08,20.78 155.99,20.79 155.86,20.80"/>
        <lane id=":n_s7_r_0_1" index="1" speed="15.00" length="0.41" shape="156.23,17.57 156.12,17.57 156.05,17.58 155.97,17.59 155.86,17.60"/>
    </edge>
    <edge id=":n_s7_r_2" function="internal">
        <lane id=":n_s7_r_2_0" index="0" speed="15.00" length="0.28" shape="155.86,11.20 156.10,11.21"/>
        <lane id=":n_s7_r_2_1" index="1" speed="15.00" length="0.28" shape="155.86,14.40 156.17,14.41"/>
    </edge>
    <edge id=":n_s8_0" function="internal">
        <lane id=":n_s8_0_0" index="0" speed="15.00" length="0.55" shape="166.40,171.94 166.80,171.56"/>
    </edge>
    <edge id=":n_s8_1" function="internal">
        <lane id=":n_s8_1_0" index="0" speed="15.00" length="0.50" shape="170.00,171.64 169.60,171.94"/>
    </edge>
    <edge id=":n_s9_0" function="internal">
        <lane id=":n_s9_0_0" index="0" speed="15.00" length="0.26" shape="201.60,89.95 201.60,89.87 201.59,89.82 201.57,89.77 201.57,89.69"/>
    </edge>
    <edge id=":n_s9_1" function="internal">
        <lane id=":n_s9_1_0" index="0" speed="15.00" length="0.25" shape="204.79,89.70 204.80,89.95"/>
    </edge>

    <edge id="e_1" from="n_s1" to="n_r1" priority="-1" shape="26.00,72.00 26.00,71.43 25.98,70.85 25.96,70.28 25.94,69.70 25.90,69.13 25.86,68.56 25.80,67.99 25.74,67.41 25.68,66.84 25.60,66.27 25.52,65.71 25.42,65.14 25.32,64.57 25.22,64.01 25.10,63.45 24.98,62.89 24.85,62.33 24.71,61.77 24.56,61.21 24.41,60.66 24.25,60.11 24.08,59.56 23.90,59.02 23.72,58.47 23.52,57.93 23.32,57.39 23.12,56.86 22.90,56.32 22.68,55.79 22.45,55.27 22.21,54.74 21.97,54.22 21.72,53.71 21.46,53.20 21.19,52.69 20.92,52.18 20.64,51.68 20.35,51.18 20.06,50.69">
        <lane id="e_1_0" index="0" speed="15.00" length="6.26" shape="21.20,72.00 21.20,71.51 21.18,71.02 21.16,70.45 21.15,69.95 21.11,69.47 21.08,68.98 21.03,68.49 20.97,67.91 20.92,67.43 20.85,66.94 20.80,66.61"/>
        <lane id="e_1_1" index="1" speed="15.00" length="6.26" shape="24.40,72.01 24.40,71.46 24.38,70.91 24.36,70.34 24.34,69.78 24.30,69.24 24.27,68.70 24.21,68.16 24.15,67.58 24.09,67.04 24.02,66.49 23.94,65.96 23.84,65.42 23.76,64.93"/>
    </edge>
    <edge id="e_10" from="n_r3" to="n_s1" priority="-1" shape="36.38,60.21 35.91,60.42 35.45,60.65 34.99,60.88 34.54,61.14 34.11,61.40 33.67,61.68 33.25,61.97 32.84,62.27 32.43,62.59 32.04,62.91 31.65,63.25 31.28,63.60 30.91,63.96 30.56,64.33 30.22,64.72 29.89,65.11 29.57,65.51 29.26,65.92 28.97,66.34 28.69,66.77 28.42,67.21 28.16,67.65 27.92,68.10 27.69,68.56 27.48,69.03 27.28,69.50 27.09,69.98 26.92,70.46 26.76,70.95 26.62,71.44 26.49,71.94 26.37,72.44 26.27,72.94 26.19,73.44 26.12,73.95 26.07,74.46 26.03,74.97 26.01,75.49 26.00,76.00">
        <lane id="e_10_0" index="0" speed="15.00" length="12.29" shape="38.34,64.59 37.96,64.76 37.60,64.94 37.27,65.11 36.98,65.27 36.64,65.48 36.32,65.68 36.03,65.88 35.73,66.10 35.43,66.34 35.14,66.57 34.88,66.80 34.60,67.06 34.33,67.33 34.11,67.56 33.86,67.85 33.60,68.16 33.36,68.46 33.15,68.73 32.96,69.01 32.75,69.33 32.53,69.69 32.34,70.00 32.18,70.30 32.03,70.61 31.88,70.95 31.72,71.32 31.58,71.67 31.46,72.02"/>
        <lane id="e_10_1" index="1" speed="15.00" length="12.29" shape="37.05,61.66 36.59,61.87 36.17,62.08 35.75,62.29 35.35,62.52 34.95,62.76 34.55,63.01 34.18,63.27 33.80,63.55 33.43,63.84 33.07,64.13 32.73,64.43 32.39,64.75 32.05,65.08 31.74,65.41 31.43,65.76 31.13,66.13 30.83,66.49 30.56,66.86 30.30,67.23 30.04,67.62 29.79,68.04 29.55,68.43 29.34,68.83 29.14,69.24 28.95,69.67 28.76,70.11 28.59,70.54 28.43,70.98 28.29,71.42 28.16,71.86 28.12,72.02"/>
    </edge>
    <edge id="e_11" from="n_s1" to="n_i1" priority="-1">
        <lane id="e_11_0" index="0" speed="15.00" length="25.66" shape="30.80,73.94 30.80,99.60"/>
        <lane id="e_11_1" index="1" speed="15.00" length="25.66" shape="27.60,73.94 27.60,99.60"/>
    </edge>
    <edge id="e_12" from="n_i1" to="n_b1" priority="-1">
        <lane id="e_12_0" index="0" speed="15.00" length="31.83" shape="30.80,120.40 30.80,152.23"/>
        <lane id="e_12_1" index="1" speed="15.00" length="31.83" shape="27.60,120.40 27.60,152.23"/>
    </edge>
    <edge id="e_13" from="n_b1" to="n_b2" priority="-1">
        <lane id="e_13_0" index="0" speed="15.00" length="4.16" shape="30.80,159.84 30.80,164.00"/>
        <lane id="e_13_1" index="1" speed="15.00" length="4.16" shape="27.60,159.84 27.60,164.00"/>
    </edge>
    <edge id="e_14" from="n_b2" to="n_i2" priority="-1">
        <lane id="e_14_0" index="0" speed="15.00" length="16.80" shape="27.60,172.00 27.60,188.80"/>
    </edge>
    <edge id="e_15" from="n_i2" to="n_s12" priority="-1">
        <lane id="e_15_0" index="0" speed="15.00" length="5.86" shape="27.60,203.20 27.60,209.06"/>
    </edge>
    <edge id="e_16" from="n_s12" to="n_s13" priority="-1" shape="26.00,208.40 26.02,209.27 26.07,210.14 26.16,211.00 26.28,211.86 26.44,212.72 26.63,213.57 26.85,214.41 27.11,215.24 27.40,216.06 27.73,216.87 28.08,217.66 28.47,218.44 28.89,219.20 29.34,219.94 29.82,220.67 30.33,221.38 30.87,222.06 31.43,222.72 32.02,223.36 32.64,223.98 33.28,224.57 33.94,225.13 34.62,225.67 35.33,226.18 36.06,226.66 36.80,227.11 37.56,227.53 38.34,227.92 39.13,228.27 39.94,228.60 40.76,228.89 41.59,229.15 42.43,229.37 43.28,229.56 44.14,229.72 45.00,229.84 45.86,229.93 46.73,229.98 47.60,230.00">
        <lane id="e_16_0" index="0" speed="15.00" length="30.55" shape="27.62,209.30 27.66,210.01 27.75,210.81 27.86,211.60 28.01,212.40 28.18,213.19 28.39,213.97 28.63,214.73 28.90,215.49 29.20,216.24 29.53,216.98 29.89,217.70 30.27,218.40 30.69,219.08 31.14,219.76 31.61,220.42 32.11,221.04 32.63,221.66 33.17,222.25 33.75,222.83 34.34,223.37 34.96,223.89 35.58,224.39 36.24,224.86 36.92,225.31 37.60,225.73 38.30,226.11 39.02,226.47 39.76,226.80 40.51,227.10 41.27,227.37 42.03,227.61 42.81,227.82 43.60,227.99 44.40,228.14 45.19,228.25 45.99,228.34 46.79,228.38 47.64,228.40"/>
    </edge>
    <edge id="e_17" from="n_r2" to="n_m1_b" priority="-1">
        <lane id="e_17_0" index="0" speed="15.00" length="18.03" shape="55.17,11.20 73.20,11.20"/>
        <lane id="e_17_1" index="1" speed="15.00" length="18.03" shape="55.17,14.40 73.20,14.40"/>
    </edge>
    <edge id="e_18" from="n_b1" to="n_s2" priority="-1" shape="26.00,144.40 26.02,145.22 26.07,146.03 26.16,146.84 26.29,147.64 26.45,148.44 26.65,149.24 26.88,150.02 27.14,150.79 27.44,151.55 27.78,152.29 28.14,153.02 28.54,153.73 28.97,154.42 29.43,155.10 29.92,155.75 30.44,156.38 30.98,156.99 31.55,157.57 32.15,158.13 32.77,158.66 33.41,159.16 34.08,159.63 34.76,160.07 35.46,160.48 36.19,160.86 36.92,161.21 37.68,161.53 38.44,161.81 39.22,162.06 40.01,162.27 40.80,162.44 41.60,162.59 42.41,162.69 43.23,162.76 44.04,162.80 44.86,162.79 45.67,162.76 46.48,162.68 47.29,162.57">
        <lane id="e_18_0" index="0" speed="15.00" length="11.16" shape="35.67,158.75 36.23,159.08 36.91,159.43 37.58,159.75 38.27,160.04 38.96,160.30 39.67,160.52 40.38,160.71 41.12,160.87 41.85,161.01 42.58,161.10 43.34,161.16 44.07,161.20 44.82,161.19 45.56,161.16 46.38,161.08"/>
    </edge>
    <edge id="e_19" from="n_s2" to="n_s3" priority="-1" shape="46.11,162.94 46.90,162.86 47.70,162.81 48.50,162.80 49.30,162.82 50.10,162.88 50.90,162.97 51.68,163.10 52.47,163.26 53.24,163.45 54.01,163.68 54.77,163.94 55.51,164.23 56.24,164.55 56.96,164.91 57.66,165.30 58.34,165.72 59.00,166.16 59.65,166.64 60.27,167.14 60.87,167.67 61.45,168.23 62.00,168.80 62.52,169.41 63.02,170.03 63.50,170.68 63.94,171.34 64.35,172.03 64.74,172.73 65.09,173.45 65.41,174.18 65.70,174.93 65.95,175.69 66.18,176.45 66.37,177.23 66.52,178.02 66.64,178.81 66.73,179.60 66.78,180.40 66.80,181.20">
        <lane id="e_19_0" index="0" speed="15.00" length="31.04" shape="46.64,161.28 46.77,161.27 47.64,161.21 48.51,161.20 49.38,161.22 50.25,161.29 51.12,161.39 51.97,161.53 52.82,161.70 53.66,161.91 54.50,162.16 55.32,162.44 56.12,162.75 56.92,163.10 57.71,163.50 58.47,163.92 59.20,164.37 59.92,164.85 60.63,165.37 61.30,165.92 61.96,166.49 62.58,167.10 63.19,167.73 63.75,168.39 64.29,169.05 64.81,169.76 65.29,170.49 65.74,171.23 66.16,171.99 66.54,172.78 66.89,173.57 67.21,174.39 67.48,175.21 67.72,176.03 67.93,176.89 68.10,177.75 68.23,178.60 68.28,179.07"/>
    </edge>
    <edge id="e_2" from="n_i1" to="n_s1" priority="-1">
        <lane id="e_2_0" index="0" speed="15.00" length="25.66" shape="21.20,99.60 21.20,73.94"/>
        <lane id="e_2_1" index="1" speed="15.00" length="25.66" shape="24.40,99.60 24.40,73.94"/>
    </edge>
    <edge id="e_20" from="n_s13" to="n_i5" priority="-1">
        <lane id="e_20_0" index="0" speed="15.00" length="66.86" shape="47.94,228.40 114.80,228.40"/>
    </edge>
    <edge id="e_21" from="n_m1_u" to="n_r4_tmp" priority="-1" shape="75.60,16.00 75.16,16.00 74.73,16.02 74.30,16.04 73.86,16.07 73.43,16.11 73.00,16.16 72.56,16.21 72.13,16.28 71.71,16.35 71.28,16.44 70.85,16.53 70.43,16.63 70.01,16.74 69.59,16.85 69.17,16.98 68.76,17.11 68.35,17.25 67.94,17.40 67.54,17.56 67.13,17.73 66.74,17.90 66.34,18.08 65.95,18.28 65.56,18.47 65.18,18.68 64.80,18.89 64.43,19.11 64.06,19.34 63.69,19.58 63.33,19.82 62.97,20.07 62.62,20.33 62.28,20.60 61.94,20.87 61.60,21.15 61.28,21.43 60.95,21.72 60.64,22.02 60.33,22.33">
        <lane id="e_21_0" index="0" speed="15.00" length="13.58" shape="75.60,20.80 75.27,20.80 74.95,20.81 74.58,20.83 74.24,20.85 73.93,20.88 73.55,20.93 73.22,20.96 72.91,21.02 72.60,21.07 72.26,21.14 71.90,21.21 71.59,21.29 71.23,21.38 70.91,21.47 70.60,21.56 70.26,21.67 69.95,21.78 69.66,21.88 69.35,22.01 69.01,22.15 68.68,22.29 68.42,22.41 68.10,22.57 67.77,22.73 67.50,22.88 67.19,23.05 66.92,23.21 66.63,23.39 66.33,23.59 66.03,23.79 65.77,23.97 65.54,24.14 65.27,24.36 64.96,24.60 64.71,24.81 64.44,25.04 64.35,25.12"/>
        <lane id="e_21_1" index="1" speed="15.00" length="13.58" shape="75.60,17.60 75.20,17.60 74.80,17.62 74.39,17.64 73.99,17.66 73.60,17.70 73.18,17.75 72.78,17.79 72.39,17.86 72.01,17.92 71.61,18.01 71.20,18.09 70.82,18.18 70.42,18.29 70.03,18.39 69.65,18.51 69.26,18.63 68.88,18.76 68.51,18.89 68.14,19.04 67.76,19.20 67.39,19.36 67.03,19.52 66.67,19.71 66.30,19.89 65.95,20.08 65.60,20.28 65.26,20.48 64.92,20.69 64.57,20.92 64.23,21.14 63.90,21.37 63.59,21.60 63.28,21.85 62.95,22.11 62.64,22.37 62.33,22.63 62.08,22.85"/>
    </edge>
    <edge id="e_22" from="n_i2" to="n_m3" priority="-1">
        <lane id="e_22_0" index="0" speed="15.00" length="40.14" shape="33.20,194.40 73.34,194.40"/>
    </edge>
    <edge id="e_23" from="n_m3" to="n_i2" priority="-1">
        <lane id="e_23_0" index="0" speed="15.00" length="40.14" shape="73.34,197.60 33.20,197.60"/>
    </edge>
    <edge id="e_24" from="n_s3" to="n_m3" priority="-1" shape="66.80,177.60 66.82,178.34 66.86,179.08 66.93,179.82 67.04,180.55 67.17,181.28 67.33,182.00 67.53,182.72 67.75,183.43 68.00,184.12 68.27,184.81 68.58,185.49 68.91,186.15 69.26,186.80 69.65,187.43 70.06,188.05 70.49,188.65 70.95,189.24 71.43,189.80 71.93,190.35 72.45,190.87 73.00,191.37 73.56,191.85 74.15,192.31 74.75,192.74 75.37,193.15 76.00,193.54 76.65,193.89 77.31,194.22 77.99,194.53 78.68,194.80 79.37,195.05 80.08,195.27 80.80,195.46 81.52,195.63 82.25,195.76 82.98,195.87 83.72,195.94 84.46,195.98 85.20,196.00">
        <lane id="e_24_0" index="0" speed="15.00" length="11.95" shape="68.52,179.60 68.62,180.29 68.74,180.97 68.88,181.61 69.07,182.27 69.27,182.92 69.50,183.56 69.74,184.19 70.02,184.80 70.33,185.41 70.65,186.00 71.00,186.57 71.38,187.14 71.77,187.69 72.19,188.23 72.63,188.74 73.09,189.25 73.55,189.71 73.87,190.00"/>
    </edge>
    <edge id="e_25" from="n_i1" to="n_m2" priority="-1">
        <lane id="e_25_0" index="0" speed="15.00" length="46.62" shape="36.40,105.20 83.02,105.20"/>
        <lane id="e_25_1" index="1" speed="15.00" length="46.62" shape="36.40,108.40 83.02,108.40"/>
    </edge>
    <edge id="e_26" from="n_m2" to="n_i1" priority="-1">
        <lane id="e_26_0" index="0" speed="15.00" length="46.62" shape="83.02,114.80 36.40,114.80"/>
        <lane id="e_26_1" index="1" speed="15.00" length="46.62" shape="83.02,111.60 36.40,111.60"/>
    </edge>
    <edge id="e_27" from="n_s13" to="n_s12" priority="-1" shape="47.60,230.00 46.73,229.98 45.86,229.93 45.00,229.84 44.14,229.72 43.28,229.56 42.43,229.37 41.59,229.15 40.76,228.89 39.94,228.60 39.13,228.27 38.34,227.92 37.56,227.53 36.80,227.11 36.06,226.66 35.33,226.18 34.62,225.67 33.94,225.13 33.28,224.57 32.64,223.98 32.02,223.36 31.43,222.72 30.87,222.06 30.33,221.38 29.82,220.67 29.34,219.94 28.89,219.20 28.47,218.44 28.08,217.66 27.73,216.87 27.40,216.06 27.11,215.24 26.85,214.41 26.63,213.57 26.44,212.72 26.28,211.86 26.16,211.00 26.07,210.14 26.02,209.27 26.00,208.40">
        <lane id="e_27_0" index="0" speed="15.00" length="35.43" shape="47.56,231.60 46.67,231.58 45.73,231.52 44.81,231.43 43.88,231.30 42.96,231.13 42.05,230.92 41.15,230.69 40.25,230.41 39.37,230.10 38.50,229.74 37.66,229.37 36.82,228.95 36.00,228.49 35.20,228.01 34.42,227.50 33.66,226.95 32.92,226.37 32.22,225.77 31.53,225.13 30.87,224.47 30.23,223.78 29.63,223.08 29.05,222.34 28.50,221.58 27.99,220.80 27.51,220.00 27.05,219.18 26.63,218.34 26.26,217.50 25.90,216.63 25.59,215.75 25.31,214.85 25.08,213.95 24.87,213.04 24.70,212.12 24.57,211.19 24.48,210.27 24.42,209.37"/>
    </edge>
    <edge id="e_28_b" from="n_m1_b" to="n_m4" priority="-1">
        <lane id="e_28_b_0" index="0" speed="15.00" length="28.82" shape="73.20,11.20 102.02,11.20"/>
        <lane id="e_28_b_1" index="1" speed="15.00" length="28.82" shape="73.20,14.40 102.02,14.40"/>
    </edge>
    <edge id="e_29_u" from="n_m4" to="n_m1_u" priority="-1">
        <lane id="e_29_u_0" index="0" speed="15.00" length="8.87" shape="102.02,20.80 93.14,20.80"/>
        <lane id="e_29_u_1" index="1" speed="15.00" length="8.87" shape="102.02,17.60 93.14,17.60"/>
    </edge>
    <edge id="e_3" from="n_b1" to="n_i1" priority="-1">
        <lane id="e_3_0" index="0" speed="15.00" length="31.83" shape="21.20,152.23 21.20,120.40"/>
        <lane id="e_3_1" index="1" speed="15.00" length="31.83" shape="24.40,152.23 24.40,120.40"/>
    </edge>
    <edge id="e_30" from="n_m2" to="n_s5" priority="-1" shape="75.20,110.00 75.94,109.98 76.68,109.94 77.42,109.87 78.15,109.76 78.88,109.63 79.60,109.46 80.32,109.27 81.03,109.05 81.72,108.80 82.41,108.53 83.09,108.22 83.75,107.89 84.40,107.54 85.03,107.15 85.65,106.74 86.25,106.31 86.84,105.85 87.40,105.37 87.95,104.87 88.47,104.35 88.97,103.80 89.45,103.24 89.91,102.65 90.34,102.05 90.75,101.43 91.14,100.80 91.49,100.15 91.82,99.49 92.13,98.81 92.40,98.12 92.65,97.43 92.87,96.72 93.06,96.00 93.23,95.28 93.36,94.55 93.47,93.82 93.54,93.08 93.58,92.34 93.60,91.60">
        <lane id="e_30_0" index="0" speed="15.00" length="9.23" shape="89.55,100.33 89.75,100.00 90.07,99.41 90.38,98.80 90.66,98.19 90.90,97.56 91.13,96.92 91.33,96.28 91.51,95.61 91.66,94.96 91.78,94.29 91.88,93.63 91.94,92.96 91.98,92.28 92.00,91.56"/>
    </edge>
    <edge id="e_31" from="n_s5" to="n_s4" priority="-1">
        <lane id="e_31_0" index="0" speed="15.00" length="45.09" shape="92.00,85.25 92.00,40.15"/>
    </edge>
    <edge id="e_32" from="n_s4" to="n_m1_u" priority="-1" shape="93.60,34.40 93.58,33.66 93.54,32.92 93.47,32.18 93.36,31.45 93.23,30.72 93.06,30.00 92.87,29.28 92.65,28.57 92.40,27.88 92.13,27.19 91.82,26.51 91.49,25.85 91.14,25.20 90.75,24.57 90.34,23.95 89.91,23.35 89.45,22.76 88.97,22.20 88.47,21.65 87.95,21.13 87.40,20.63 86.84,20.15 86.25,19.69 85.65,19.26 85.03,18.85 84.40,18.46 83.75,18.11 83.09,17.78 82.41,17.47 81.72,17.20 81.03,16.95 80.32,16.73 79.60,16.54 78.88,16.37 78.15,16.24 77.42,16.13 76.68,16.06 75.94,16.02 75.20,16.00">
        <lane id="e_32_0" index="0" speed="15.00" length="6.77" shape="92.00,34.44 91.98,33.72 91.94,33.04 91.88,32.37 91.78,31.71 91.66,31.04 91.51,30.39 91.33,29.72 91.13,29.08 90.90,28.44 90.67,27.85"/>
    </edge>
    <edge id="e_33" from="n_m3" to="n_i4" priority="-1">
        <lane id="e_33_0" index="0" speed="15.00" length="28.06" shape="86.74,194.40 114.80,194.40"/>
    </edge>
    <edge id="e_34" from="n_i4" to="n_m3" priority="-1">
        <lane id="e_34_0" index="0" speed="15.00" length="28.06" shape="114.80,197.60 86.74,197.60"/>
    </edge>
    <edge id="e_35" from="n_i5" to="n_s13" priority="-1">
        <lane id="e_35_0" index="0" speed="15.00" length="66.86" shape="114.80,231.60 47.94,231.60"/>
    </edge>
    <edge id="e_36" from="n_m4" to="n_s7_l" priority="-1">
        <lane id="e_36_0" index="0" speed="15.00" length="5.92" shape="119.04,11.20 124.96,11.20"/>
        <lane id="e_36_1" index="1" speed="15.00" length="5.92" shape="119.04,14.40 124.96,14.40"/>
    </edge>
    <edge id="e_37" from="n_s6" to="n_m4" priority="-1" shape="122.00,34.40 121.98,33.66 121.94,32.92 121.87,32.18 121.76,31.45 121.63,30.72 121.46,30.00 121.27,29.28 121.05,28.57 120.80,27.88 120.53,27.19 120.22,26.51 119.89,25.85 119.54,25.20 119.15,24.57 118.74,23.95 118.31,23.35 117.85,22.76 117.37,22.20 116.87,21.65 116.35,21.13 115.80,20.63 115.24,20.15 114.65,19.69 114.05,19.26 113.43,18.85 112.80,18.46 112.15,18.11 111.49,17.78 110.81,17.47 110.12,17.20 109.43,16.95 108.72,16.73 108.00,16.54 107.28,16.37 106.55,16.24 105.82,16.13 105.08,16.06 104.34,16.02 103.60,16.00">
        <lane id="e_37_0" index="0" speed="15.00" length="7.10" shape="117.20,34.53 117.18,33.85 117.15,33.28 117.11,32.76 117.02,32.23 116.93,31.69 116.80,31.16 116.66,30.60 116.50,30.10 116.41,29.86"/>
        <lane id="e_37_1" index="1" speed="15.00" length="7.10" shape="120.40,34.45 120.38,33.72 120.34,33.04 120.28,32.37 120.18,31.71 120.06,31.04 119.91,30.39 119.73,29.72 119.53,29.08 119.30,28.44 119.06,27.81 118.78,27.20 118.47,26.59 118.15,26.00 117.84,25.50"/>
    </edge>
    <edge id="e_38" from="n_s6" to="n_i3" priority="-1">
        <lane id="e_38_0" index="0" speed="15.00" length="59.42" shape="126.80,40.18 126.80,99.60"/>
        <lane id="e_38_1" index="1" speed="15.00" length="59.42" shape="123.60,40.18 123.60,99.60"/>
    </edge>
    <edge id="e_39" from="n_i3" to="n_s6" priority="-1">
        <lane id="e_39_0" index="0" speed="15.00" length="59.42" shape="117.20,99.60 117.20,40.18"/>
        <lane id="e_39_1" index="1" speed="15.00" length="59.42" shape="120.40,99.60 120.40,40.18"/>
    </edge>
    <edge id="e_4" from="n_b2" to="n_b1" priority="-1">
        <lane id="e_4_0" index="0" speed="15.00" length="4.16" shape="21.20,164.00 21.20,159.84"/>
        <lane id="e_4_1" index="1" speed="15.00" length="4.16" shape="24.40,164.00 24.40,159.84"/>
    </edge>
    <edge id="e_40" from="n_i3" to="n_b3" priority="-1">
        <lane id="e_40_0" index="0" speed="15.00" length="29.60" shape="126.80,120.40 126.80,150.00"/>
        <lane id="e_40_1" index="1" speed="15.00" length="29.60" shape="123.60,120.40 123.60,150.00"/>
    </edge>
    <edge id="e_41" from="n_b3" to="n_i3" priority="-1">
        <lane id="e_41_0" index="0" speed="15.00" length="29.60" shape="117.20,150.00 117.20,120.40"/>
        <lane id="e_41_1" index="1" speed="15.00" length="29.60" shape="120.40,150.00 120.40,120.40"/>
    </edge>
    <edge id="e_42" from="n_b3" to="n_b4" priority="-1">
        <lane id="e_42_0" index="0" speed="15.00" length="14.00" shape="126.80,150.00 126.80,164.00"/>
        <lane id="e_42_1" index="1" speed="15.00" length="14.00" shape="123.60,150.00 123.60,164.00"/>
    </edge>
    <edge id="e_43" from="n_b4" to="n_b3" priority="-1">
        <lane id="e_43_0" index="0" speed="15.00" length="14.00" shape="117.20,164.00 117.20,150.00"/>
        <lane id="e_43_1" index="1" speed="15.00" length="14.00" shape="120.40,164.00 120.40,150.00"/>
    </edge>
    <edge id="e_44" from="n_b4" to="n_i4" priority="-1">
        <lane id="e_44_0" index="0" speed="15.00" length="16.80" shape="123.60,172.00 123.60,188.80"/>
    </edge>
    <edge id="e_45" from="n_i4" to="n_b4" priority="-1">
        <lane id="e_45_0" index="0" speed="15.00" length="16.80" shape="120.40,188.80 120.40,172.00"/>
    </edge>
    <edge id="e_46" from="n_i4" to="n_i5" priority="-1">
        <lane id="e_46_0" index="0" speed="15.00" length="19.60" shape="123.60,203.20 123.60,222.80"/>
    </edge>
    <edge id="e_47" from="n_i5" to="n_i4" priority="-1">
        <lane id="e_47_0" index="0" speed="15.00" length="19.60" shape="120.40,222.80 120.40,203.20"/>
    </edge>
    <edge id="e_48" from="n_i5" to="n_i9" priority="-1">
        <lane id="e_48_0" index="0" speed="15.00" length="66.80" shape="129.20,228.40 196.00,228.40"/>
    </edge>
    <edge id="e_49" from="n_i4" to="n_m5" priority="-1">
        <lane id="e_49_0" index="0" speed="15.00" length="31.60" shape="129.20,194.40 160.80,194.40"/>
    </edge>
    <edge id="e_5" from="n_i2" to="n_b2" priority="-1">
        <lane id="e_5_0" index="0" speed="15.00" length="16.80" shape="24.40,188.80 24.40,172.00"/>
    </edge>
    <edge id="e_50" from="n_i3" to="n_b5" priority="-1">
        <lane id="e_50_0" index="0" speed="15.00" length="31.60" shape="132.40,105.20 164.00,105.20"/>
        <lane id="e_50_1" index="1" speed="15.00" length="31.60" shape="132.40,108.40 164.00,108.40"/>
    </edge>
    <edge id="e_51" from="n_s7_l" to="n_m4" priority="-1">
        <lane id="e_51_0" index="0" speed="15.00" length="5.92" shape="124.96,20.80 119.04,20.80"/>
        <lane id="e_51_1" index="1" speed="15.00" length="5.92" shape="124.96,17.60 119.04,17.60"/>
    </edge>
    <edge id="e_52" from="n_s7_l" to="n_s6" priority="-1" shape="140.40,16.00 139.66,16.02 138.92,16.06 138.18,16.13 137.45,16.24 136.72,16.37 136.00,16.54 135.28,16.73 134.57,16.95 133.88,17.20 133.19,17.47 132.51,17.78 131.85,18.11 131.20,18.46 130.57,18.85 129.95,19.26 129.35,19.69 128.76,20.15 128.20,20.63 127.65,21.13 127.13,21.65 126.63,22.20 126.15,22.76 125.69,23.35 125.26,23.95 124.85,24.57 124.46,25.20 124.11,25.85 123.78,26.51 123.47,27.19 123.20,27.88 122.95,28.57 122.73,29.28 122.54,30.00 122.37,30.72 122.24,31.45 122.13,32.18 122.06,32.92 122.02,33.66 122.00,34.40">
        <lane id="e_52_0" index="0" speed="15.00" length="6.97" shape="127.59,29.86 127.50,30.10 127.34,30.60 127.20,31.16 127.07,31.69 126.98,32.23 126.89,32.76 126.85,33.28 126.82,33.85 126.80,34.28"/>
        <lane id="e_52_1" index="1" speed="15.00" length="6.97" shape="126.16,25.50 125.85,26.00 125.53,26.59 125.22,27.20 124.94,27.81 124.70,28.44 124.47,29.08 124.27,29.72 124.09,30.39 123.94,31.04 123.82,31.71 123.72,32.37 123.66,33.04 123.62,33.72 123.60,34.44"/>
    </edge>
    <edge id="e_53" from="n_s7_r" to="n_r7" priority="-1" shape="154.00,16.05 155.44,16.02 156.87,16.00 158.31,16.00 159.74,16.01 161.18,16.03 162.61,16.07 164.05,16.12 165.48,16.18 166.92,16.26 168.35,16.35 169.78,16.45 171.21,16.57 172.64,16.70 174.07,16.84 175.50,17.00 176.93,17.17 178.35,17.35 179.77,17.55 181.19,17.76 182.61,17.98 184.03,18.22 185.44,18.47 186.85,18.73 188.26,19.01 189.67,19.30 191.07,19.60 192.47,19.92 193.87,20.25 195.26,20.59 196.66,20.94 198.04,21.31 199.43,21.69 200.81,22.09 202.19,22.49 203.56,22.91 204.93,23.34 206.30,23.79 207.66,24.25 209.01,24.72">
        <lane id="e_53_0" index="0" speed="15.00" length="35.08" shape="156.10,11.21 156.84,11.20 158.33,11.20 159.79,11.21 161.28,11.23 162.76,11.27 164.23,11.32 165.71,11.39 167.20,11.47 168.67,11.56 170.15,11.66 171.63,11.79 173.09,11.92 174.57,12.07 176.05,12.23 177.52,12.41 178.99,12.59 180.46,12.80 181.91,13.01 183.38,13.24 184.85,13.49 186.29,13.75 187.75,14.02 189.21,14.31 190.66,14.60 191.50,14.78"/>
        <lane id="e_53_1" index="1" speed="15.00" length="35.08" shape="156.17,14.41 156.86,14.40 158.32,14.40 159.76,14.41 161.21,14.43 162.66,14.47 164.11,14.52 165.56,14.58 167.01,14.66 168.46,14.75 169.90,14.85 171.35,14.98 172.79,15.11 174.24,15.25 175.68,15.41 177.13,15.58 178.56,15.76 180.00,15.97 181.43,16.18 182.87,16.40 184.30,16.64 185.72,16.90 187.15,17.16 188.58,17.44 190.00,17.73 190.44,17.83"/>
    </edge>
    <edge id="e_54" from="n_b5" to="n_i3" priority="-1">
        <lane id="e_54_0" index="0" speed="15.00" length="31.60" shape="164.00,114.80 132.40,114.80"/>
        <lane id="e_54_1" index="1" speed="15.00" length="31.60" shape="164.00,111.60 132.40,111.60"/>
    </edge>
    <edge id="e_55" from="n_m5" to="n_s8" priority="-1">
        <lane id="e_55_0" index="0" speed="15.00" length="16.86" shape="166.40,188.80 166.40,171.94"/>
    </edge>
    <edge id="e_56" from="n_s8" to="n_s14" priority="-1" shape="168.40,171.60 168.42,170.73 168.47,169.86 168.56,169.00 168.68,168.14 168.84,167.28 169.03,166.43 169.25,165.59 169.51,164.76 169.80,163.94 170.13,163.13 170.48,162.34 170.87,161.56 171.29,160.80 171.74,160.06 172.22,159.33 172.73,158.62 173.27,157.94 173.83,157.28 174.42,156.64 175.04,156.02 175.68,155.43 176.34,154.87 177.02,154.33 177.73,153.82 178.46,153.34 179.20,152.89 179.96,152.47 180.74,152.08 181.53,151.73 182.34,151.40 183.16,151.11 183.99,150.85 184.83,150.63 185.68,150.44 186.54,150.28 187.40,150.16 188.26,150.07 189.13,150.02 190.00,150.00">
        <lane id="e_56_0" index="0" speed="15.00" length="36.23" shape="166.80,171.56 166.82,170.67 166.88,169.73 166.97,168.81 167.10,167.88 167.27,166.96 167.48,166.05 167.71,165.15 167.99,164.25 168.30,163.37 168.66,162.50 169.03,161.66 169.45,160.82 169.91,160.00 170.39,159.20 170.90,158.42 171.45,157.66 172.03,156.92 172.63,156.22 173.27,155.53 173.93,154.87 174.62,154.23 175.32,153.63 176.06,153.05 176.82,152.50 177.60,151.99 178.40,151.51 179.22,151.05 180.06,150.63 180.90,150.26 181.77,149.90 182.65,149.59 183.55,149.31 184.45,149.08 185.36,148.87 186.28,148.70 187.21,148.57 188.13,148.48 189.07,148.42 189.83,148.40"/>
    </edge>
    <edge id="e_57" from="n_s8" to="n_m5" priority="-1">
        <lane id="e_57_0" index="0" speed="15.00" length="16.86" shape="169.60,171.94 169.60,188.80"/>
    </edge>
    <edge id="e_58" from="n_m5" to="n_i8" priority="-1">
        <lane id="e_58_0" index="0" speed="15.00" length="20.80" shape="175.20,194.40 196.00,194.40"/>
    </edge>
    <edge id="e_59" from="n_m5" to="n_i4" priority="-1">
        <lane id="e_59_0" index="0" speed="15.00" length="31.60" shape="160.80,197.60 129.20,197.60"/>
    </edge>
    <edge id="e_6" from="n_s12" to="n_i2" priority="-1">
        <lane id="e_6_0" index="0" speed="15.00" length="5.86" shape="24.40,209.06 24.40,203.20"/>
    </edge>
    <edge id="e_60" from="n_b5" to="n_b6" priority="-1">
        <lane id="e_60_0" index="0" speed="15.00" length="14.00" shape="164.00,105.20 178.00,105.20"/>
        <lane id="e_60_1" index="1" speed="15.00" length="14.00" shape="164.00,108.40 178.00,108.40"/>
    </edge>
    <edge id="e_61" from="n_b6" to="n_b5" priority="-1">
        <lane id="e_61_0" index="0" speed="15.00" length="14.00" shape="178.00,114.80 164.00,114.80"/>
        <lane id="e_61_1" index="1" speed="15.00" length="14.00" shape="178.00,111.60 164.00,111.60"/>
    </edge>
    <edge id="e_62" from="n_s14" to="n_s8" priority="-1" shape="190.00,150.00 189.13,150.02 188.26,150.07 187.40,150.16 186.54,150.28 185.68,150.44 184.83,150.63 183.99,150.85 183.16,151.11 182.34,151.40 181.53,151.73 180.74,152.08 179.96,152.47 179.20,152.89 178.46,153.34 177.73,153.82 177.02,154.33 176.34,154.87 175.68,155.43 175.04,156.02 174.42,156.64 173.83,157.28 173.27,157.94 172.73,158.62 172.22,159.33 171.74,160.06 171.29,160.80 170.87,161.56 170.48,162.34 170.13,163.13 169.80,163.94 169.51,164.76 169.25,165.59 169.03,166.43 168.84,167.28 168.68,168.14 168.56,169.00 168.47,169.86 168.42,170.73 168.40,171.60">
        <lane id="e_62_0" index="0" speed="15.00" length="31.35" shape="189.90,151.60 189.19,151.62 188.39,151.66 187.59,151.75 186.80,151.86 186.00,152.01 185.21,152.18 184.43,152.39 183.67,152.63 182.91,152.90 182.16,153.20 181.42,153.53 180.70,153.89 180.00,154.27 179.32,154.69 178.64,155.14 177.98,155.61 177.36,156.11 176.74,156.63 176.15,157.17 175.57,157.75 175.03,158.34 174.51,158.96 174.01,159.58 173.54,160.24 173.09,160.92 172.67,161.60 172.29,162.30 171.93,163.02 171.60,163.76 171.30,164.51 171.03,165.27 170.79,166.03 170.58,166.81 170.41,167.60 170.26,168.40 170.15,169.19 170.06,169.99 170.02,170.79 170.00,171.64"/>
    </edge>
    <edge id="e_63" from="n_r5" to="n_s7_r" priority="-1" shape="183.20,41.20 183.18,40.18 183.12,39.17 183.02,38.16 182.87,37.16 182.69,36.16 182.47,35.17 182.20,34.19 181.90,33.22 181.56,32.26 181.18,31.32 180.77,30.40 180.31,29.49 179.82,28.60 179.30,27.73 178.74,26.88 178.15,26.06 177.52,25.26 176.86,24.49 176.17,23.74 175.46,23.03 174.71,22.34 173.94,21.68 173.14,21.05 172.32,20.46 171.47,19.90 170.60,19.38 169.71,18.89 168.80,18.43 167.88,18.02 166.94,17.64 165.98,17.30 165.01,17.00 164.03,16.73 163.04,16.51 162.04,16.33 161.04,16.18 160.03,16.08 159.01,16.02 158.00,16.00">
        <lane id="e_63_0" index="0" speed="15.00" length="21.74" shape="173.45,27.88 173.27,27.68 172.71,27.06 172.14,26.49 171.52,25.93 170.89,25.39 170.25,24.88 169.60,24.41 168.92,23.97 168.21,23.54 167.47,23.14 166.74,22.77 166.00,22.44 165.24,22.13 164.47,21.86 163.66,21.61 162.87,21.39 162.09,21.22 161.26,21.07 160.45,20.94 159.65,20.87 158.82,20.82 156.30,20.77"/>
        <lane id="e_63_1" index="1" speed="15.00" length="21.74" shape="177.23,27.53 176.87,27.02 176.28,26.28 175.66,25.55 175.02,24.85 174.35,24.18 173.65,23.54 172.92,22.92 172.18,22.33 171.41,21.78 170.62,21.26 169.80,20.77 168.96,20.31 168.11,19.88 167.25,19.49 166.37,19.14 165.48,18.82 164.56,18.54 163.64,18.28 162.72,18.08 161.78,17.91 160.84,17.77 159.90,17.68 158.95,17.62 156.23,17.57"/>
    </edge>
    <edge id="e_64" from="n_r7" to="n_r8" priority="-1" shape="203.20,23.60 204.91,23.66 206.61,23.85 208.29,24.17 209.95,24.60 211.57,25.16 213.14,25.84 214.66,26.63 216.11,27.52 217.50,28.53 218.81,29.63 220.03,30.83 221.16,32.11 222.19,33.48 223.12,34.92 223.95,36.42 224.66,37.97 225.25,39.58 225.72,41.22 226.07,42.90 226.30,44.60 226.40,46.30 226.37,48.02 226.22,49.72 225.94,51.41 225.54,53.07 225.01,54.70 224.37,56.29 223.61,57.82 222.75,59.30 221.77,60.70 220.70,62.04 219.53,63.28 218.27,64.44 216.92,65.50 215.51,66.47 214.02,67.32 212.48,68.06 210.89,68.69 209.26,69.20">
        <lane id="e_64_0" index="0" speed="15.00" length="66.05" shape="209.32,19.48 211.34,20.00 213.31,20.68 215.20,21.50 217.03,22.45 218.78,23.53 220.46,24.75 222.04,26.08 223.52,27.53 224.88,29.07 226.13,30.73 227.24,32.45 228.24,34.26 229.10,36.14 229.82,38.09 230.38,40.07 230.80,42.09 231.08,44.14 231.20,46.20 231.17,48.27 230.99,50.32 230.65,52.37 230.16,54.38 229.52,56.34 228.75,58.26 227.84,60.10 226.80,61.89 225.62,63.58 224.33,65.19 222.91,66.70 221.38,68.10 219.77,69.37 218.06,70.54 216.25,71.57 214.41,72.46 214.15,72.56"/>
        <lane id="e_64_1" index="1" speed="15.00" length="66.05" shape="209.20,22.75 210.41,23.07 212.15,23.67 213.83,24.39 215.45,25.24 217.00,26.19 218.49,27.27 219.89,28.45 221.19,29.73 222.40,31.10 223.50,32.56 224.49,34.10 225.38,35.70 226.14,37.36 226.77,39.08 227.27,40.84 227.65,42.63 227.89,44.45 228.00,46.27 227.97,48.10 227.81,49.92 227.51,51.73 227.08,53.51 226.51,55.25 225.83,56.95 225.02,58.58 224.10,60.16 223.05,61.66 221.91,63.09 220.66,64.42 219.31,65.66 217.87,66.79 216.36,67.83 214.76,68.74 213.19,69.50"/>
    </edge>
    <edge id="e_65" from="n_r8" to="n_r6" priority="-1" shape="209.26,69.20 208.90,69.29 208.53,69.38 208.17,69.46 207.80,69.54 207.44,69.61 207.07,69.68 206.70,69.74 206.33,69.79 205.96,69.84 205.59,69.88 205.21,69.91 204.84,69.94 204.47,69.96 204.09,69.98 203.72,69.99 203.35,70.00 202.97,70.00 202.60,69.99 202.23,69.98 201.85,69.96 201.48,69.94 201.11,69.90 200.74,69.87 200.36,69.83 199.99,69.78 199.62,69.72 199.26,69.66 198.89,69.60 198.52,69.52 198.16,69.44 197.79,69.36 197.43,69.27 197.07,69.18 196.71,69.07 196.35,68.96 195.99,68.85 195.64,68.73 195.29,68.61 194.94,68.48">
        <lane id="e_65_0" index="0" speed="15.00" length="0.15" shape="202.18,74.78 202.08,74.78"/>
        <lane id="e_65_1" index="1" speed="15.00" length="0.15" shape="202.43,71.64 202.23,71.62"/>
    </edge>
    <edge id="e_66" from="n_r6" to="n_r5" priority="-1" shape="194.94,68.48 194.14,68.16 193.35,67.81 192.58,67.43 191.82,67.02 191.08,66.58 190.36,66.12 189.65,65.63 188.96,65.12 188.30,64.58 187.65,64.01 187.02,63.43 186.42,62.82 185.83,62.18 185.28,61.53 184.74,60.86 184.23,60.16 183.75,59.45 183.30,58.72 182.87,57.97 182.47,57.21 182.10,56.44 181.75,55.65 181.44,54.85 181.16,54.04 180.90,53.22 180.68,52.39 180.49,51.55 180.33,50.70 180.20,49.85 180.10,49.00 180.04,48.14 180.00,47.28 180.00,46.42 180.03,45.56 180.10,44.71 180.19,43.85 180.31,43.00 180.47,42.16 180.66,41.32">
        <lane id="e_66_0" index="0" speed="15.00" length="33.30" shape="188.89,70.86 188.56,70.67 187.70,70.12 186.86,69.54 186.01,68.91 185.20,68.24 184.44,67.58 183.68,66.88 182.94,66.13 182.23,65.36 181.58,64.59 180.93,63.78 180.30,62.92 179.72,62.05 179.17,61.17 178.66,60.28 178.18,59.37 177.74,58.45 177.32,57.49 176.93,56.50 176.60,55.55 176.29,54.56 176.02,53.53 175.79,52.52 175.60,51.51 175.44,50.49 175.32,49.45 175.25,48.42 175.20,47.39 175.20,46.34 175.24,45.28 175.32,44.26 175.43,43.26 175.57,42.22 175.77,41.18 175.98,40.26"/>
        <lane id="e_66_1" index="1" speed="15.00" length="33.30" shape="190.10,67.85 189.47,67.45 188.72,66.93 187.98,66.38 187.27,65.80 186.58,65.20 185.91,64.58 185.26,63.92 184.63,63.24 184.05,62.55 183.47,61.83 182.92,61.08 182.41,60.32 181.92,59.54 181.47,58.74 181.04,57.93 180.65,57.11 180.27,56.26 179.94,55.40 179.64,54.54 179.36,53.67 179.13,52.77 178.92,51.87 178.75,50.97 178.61,50.06 178.51,49.15 178.44,48.23 178.40,47.32 178.40,46.39 178.43,45.47 178.51,44.56 178.60,43.65 178.73,42.74 178.90,41.83 179.10,40.97"/>
    </edge>
    <edge id="e_67" from="n_r8" to="n_s9" priority="-1" shape="214.52,67.32 213.99,67.70 213.47,68.10 212.96,68.51 212.46,68.94 211.97,69.37 211.49,69.82 211.02,70.28 210.56,70.75 210.11,71.23 209.68,71.72 209.26,72.23 208.85,72.74 208.45,73.26 208.07,73.80 207.70,74.34 207.34,74.89 207.00,75.45 206.67,76.02 206.35,76.59 206.05,77.17 205.76,77.76 205.49,78.36 205.23,78.96 204.99,79.57 204.76,80.19 204.55,80.81 204.35,81.44 204.17,82.07 204.00,82.70 203.85,83.34 203.71,83.98 203.59,84.63 203.49,85.28 203.40,85.93 203.33,86.58 203.27,87.23 203.23,87.89 203.21,88.54 203.20,89.20">
        <lane id="e_67_0" index="0" speed="15.00" length="8.56" shape="206.08,81.28 205.88,81.90 205.71,82.50 205.55,83.09 205.41,83.69 205.28,84.30 205.17,84.90 205.07,85.51 204.99,86.13 204.92,86.74 204.87,87.35 204.83,87.96 204.81,88.58 204.79,89.70"/>
    </edge>
    <edge id="e_68" from="n_s9" to="n_r6" priority="-1" shape="203.20,90.80 203.20,90.37 203.18,89.94 203.16,89.51 203.14,89.08 203.10,88.65 203.05,88.22 203.00,87.79 202.94,87.37 202.87,86.94 202.79,86.52 202.71,86.10 202.62,85.68 202.52,85.26 202.41,84.84 202.29,84.42 202.17,84.01 202.03,83.60 201.89,83.20 201.75,82.79 201.59,82.39 201.43,81.99 201.26,81.59 201.08,81.20 200.90,80.81 200.70,80.43 200.50,80.04 200.30,79.67 200.08,79.29 199.86,78.92 199.64,78.56 199.40,78.20 199.16,77.84 198.91,77.49 198.66,77.14 198.39,76.80 198.13,76.46 197.85,76.13 197.57,75.80 197.29,75.48">
        <lane id="e_68_0" index="0" speed="15.00" length="10.02" shape="201.57,89.69 201.56,89.58 201.54,89.19 201.51,88.82 201.46,88.40 201.41,88.00 201.36,87.61 201.29,87.22 201.22,86.82 201.14,86.42 201.06,86.03 200.97,85.65 200.87,85.26 200.75,84.86 200.64,84.49 200.52,84.12 200.38,83.72 200.25,83.35 200.10,82.98 199.95,82.60 199.80,82.24 199.63,81.87 199.47,81.52 199.28,81.17 199.08,80.79 198.90,80.45 198.75,80.18"/>
    </edge>
    <edge id="e_69" from="n_b6" to="n_i6" priority="-1">
        <lane id="e_69_0" index="0" speed="15.00" length="10.00" shape="186.00,108.40 196.00,108.40"/>
    </edge>
    <edge id="e_7" from="n_r1" to="n_r2" priority="-1" shape="18.72,49.48 18.06,48.49 17.45,47.47 16.91,46.41 16.42,45.33 15.99,44.22 15.63,43.08 15.34,41.93 15.10,40.76 14.93,39.59 14.83,38.40 14.80,37.21 14.83,36.02 14.93,34.84 15.10,33.66 15.33,32.49 15.63,31.34 15.99,30.21 16.41,29.10 16.90,28.01 17.44,26.95 18.04,25.93 18.71,24.94 19.42,23.99 20.19,23.08 21.00,22.21 21.87,21.40 22.78,20.63 23.73,19.91 24.72,19.25 25.74,18.65 26.80,18.10 27.88,17.61 29.00,17.19 30.13,16.83 31.28,16.53 32.45,16.30 33.63,16.13 34.81,16.03 36.00,16.00">
        <lane id="e_7_0" index="0" speed="15.00" length="51.72" shape="14.73,52.14 14.00,51.05 13.25,49.79 12.58,48.49 11.99,47.19 11.46,45.81 11.01,44.39 10.66,43.00 10.37,41.59 10.16,40.14 10.04,38.66 10.00,37.21 10.04,35.76 10.16,34.29 10.37,32.85 10.65,31.42 11.02,30.01 11.46,28.63 11.97,27.27 12.57,25.94 13.23,24.64 13.98,23.37 14.80,22.16 15.66,21.00 16.60,19.89 17.61,18.82 18.68,17.81 19.78,16.88 20.95,16.00 22.17,15.18 23.42,14.45 24.70,13.78 26.05,13.17 27.43,12.65 28.80,12.22 30.21,11.85 31.64,11.57 33.08,11.36 34.38,11.25"/>
        <lane id="e_7_1" index="1" speed="15.00" length="51.72" shape="17.39,50.37 16.71,49.34 16.05,48.24 15.47,47.10 14.94,45.95 14.48,44.75 14.09,43.52 13.78,42.29 13.52,41.04 13.34,39.77 13.23,38.49 13.20,37.21 13.23,35.93 13.34,34.66 13.52,33.39 13.77,32.13 14.09,30.90 14.48,29.68 14.93,28.49 15.46,27.32 16.04,26.18 16.69,25.08 17.41,24.01 18.17,22.99 18.99,22.02 19.87,21.08 20.81,20.20 21.78,19.38 22.80,18.61 23.87,17.89 24.97,17.25 26.10,16.66 27.27,16.13 28.48,15.68 29.69,15.29 30.92,14.97 32.18,14.72 33.45,14.54 34.46,14.45"/>
    </edge>
    <edge id="e_70" from="n_i6" to="n_b6" priority="-1">
        <lane id="e_70_0" index="0" speed="15.00" length="10.00" shape="196.00,111.60 186.00,111.60"/>
    </edge>
    <edge id="e_71" from="n_s9" to="n_i6" priority="-1">
        <lane id="e_71_0" index="0" speed="15.00" length="12.85" shape="204.80,89.95 204.80,102.80"/>
    </edge>
    <edge id="e_72" from="n_i6" to="n_s9" priority="-1">
        <lane id="e_72_0" index="0" speed="15.00" length="12.85" shape="201.60,102.80 201.60,89.95"/>
    </edge>
    <edge id="e_73" from="n_i6" to="n_i7" priority="-1">
        <lane id="e_73_0" index="0" speed="15.00" length="25.60" shape="204.80,117.20 204.80,142.80"/>
    </edge>
    <edge id="e_74" from="n_i7" to="n_i6" priority="-1">
        <lane id="e_74_0" index="0" speed="15.00" length="25.60" shape="201.60,142.80 201.60,117.20"/>
    </edge>
    <edge id="e_75" from="n_i7" to="n_i8" priority="-1">
        <lane id="e_75_0" index="0" speed="15.00" length="31.31" shape="204.80,157.49 204.80,188.80"/>
    </edge>
    <edge id="e_76" from="n_i8" to="n_i7" priority="-1">
        <lane id="e_76_0" index="0" speed="15.00" length="31.31" shape="201.60,188.80 201.60,157.49"/>
    </edge>
    <edge id="e_77" from="n_i8" to="n_i9" priority="-1">
        <lane id="e_77_0" index="0" speed="15.00" length="19.31" shape="204.80,203.20 204.80,222.51"/>
    </edge>
    <edge id="e_78" from="n_i9" to="n_i8" priority="-1">
        <lane id="e_78_0" index="0" speed="15.00" length="19.31" shape="201.60,222.51 201.60,203.20"/>
    </edge>
    <edge id="e_79" from="n_i9" to="n_i5" priority="-1">
        <lane id="e_79_0" index="0" speed="15.00" length="66.80" shape="196.00,231.60 129.20,231.60"/>
    </edge>
    <edge id="e_80" from="n_i7" to="n_s10" priority="-1" shape="203.20,150.00 204.07,150.02 204.94,150.07 205.80,150.16 206.66,150.28 207.52,150.44 208.37,150.63 209.21,150.85 210.04,151.11 210.86,151.40 211.67,151.73 212.46,152.08 213.24,152.47 214.00,152.89 214.74,153.34 215.47,153.82 216.18,154.33 216.86,154.87 217.52,155.43 218.16,156.02 218.78,156.64 219.37,157.28 219.93,157.94 220.47,158.62 220.98,159.33 221.46,160.06 221.91,160.80 222.33,161.56 222.72,162.34 223.07,163.13 223.40,163.94 223.69,164.76 223.95,165.59 224.17,166.43 224.36,167.28 224.52,168.14 224.64,169.00 224.73,169.86 224.78,170.73 224.80,171.60">
        <lane id="e_80_0" index="0" speed="15.00" length="29.08" shape="210.40,149.55 210.55,149.59 211.43,149.90 212.30,150.26 213.14,150.63 213.98,151.05 214.80,151.51 215.60,151.99 216.38,152.50 217.14,153.05 217.88,153.63 218.58,154.23 219.27,154.87 219.93,155.53 220.57,156.22 221.17,156.92 221.75,157.66 222.30,158.42 222.81,159.20 223.29,160.00 223.75,160.82 224.17,161.66 224.54,162.50 224.90,163.37 225.21,164.25 225.49,165.15 225.72,166.05 225.93,166.96 226.10,167.88 226.23,168.81 226.32,169.73 226.38,170.67 226.40,171.57"/>
    </edge>
    <edge id="e_81" from="n_i9" to="n_s11" priority="-1" shape="203.20,230.00 204.07,229.98 204.94,229.93 205.80,229.84 206.66,229.72 207.52,229.56 208.37,229.37 209.21,229.15 210.04,228.89 210.86,228.60 211.67,228.27 212.46,227.92 213.24,227.53 214.00,227.11 214.74,226.66 215.47,226.18 216.18,225.67 216.86,225.13 217.52,224.57 218.16,223.98 218.78,223.36 219.37,222.72 219.93,222.06 220.47,221.38 220.98,220.67 221.46,219.94 221.91,219.20 222.33,218.44 222.72,217.66 223.07,216.87 223.40,216.06 223.69,215.24 223.95,214.41 224.17,213.57 224.36,212.72 224.52,211.86 224.64,211.00 224.73,210.14 224.78,209.27 224.80,208.40">
        <lane id="e_81_0" index="0" speed="15.00" length="24.07" shape="210.29,227.11 211.04,226.80 211.78,226.47 212.50,226.11 213.20,225.73 213.88,225.31 214.56,224.86 215.22,224.39 215.84,223.89 216.46,223.37 217.05,222.83 217.63,222.25 218.17,221.66 218.69,221.04 219.19,220.42 219.66,219.76 220.11,219.08 220.53,218.40 220.91,217.70 221.27,216.98 221.60,216.24 221.90,215.49 222.17,214.73 222.41,213.97 222.62,213.19 222.79,212.40 222.94,211.60 223.05,210.81 223.14,210.01 223.18,209.21 223.20,208.50"/>
    </edge>
    <edge id="e_82" from="n_s11" to="n_i9" priority="-1" shape="224.80,208.40 224.78,209.27 224.73,210.14 224.64,211.00 224.52,211.86 224.36,212.72 224.17,213.57 223.95,214.41 223.69,215.24 223.40,216.06 223.07,216.87 222.72,217.66 222.33,218.44 221.91,219.20 221.46,219.94 220.98,220.67 220.47,221.38 219.93,222.06 219.37,222.72 218.78,223.36 218.16,223.98 217.52,224.57 216.86,225.13 216.18,225.67 215.47,226.18 214.74,226.66 214.00,227.11 213.24,227.53 212.46,227.92 211.67,228.27 210.86,228.60 210.04,228.89 209.21,229.15 208.37,229.37 207.52,229.56 206.66,229.72 205.80,229.84 204.94,229.93 204.07,229.98 203.20,230.00">
        <lane id="e_82_0" index="0" speed="15.00" length="28.95" shape="226.40,208.57 226.38,209.33 226.32,210.27 226.23,211.19 226.10,212.12 225.93,213.04 225.72,213.95 225.49,214.85 225.21,215.75 224.90,216.63 224.54,217.50 224.17,218.34 223.75,219.18 223.29,220.00 222.81,220.80 222.30,221.58 221.75,222.34 221.17,223.08 220.57,223.78 219.93,224.47 219.27,225.13 218.58,225.77 217.88,226.37 217.14,226.95 216.38,227.50 215.60,228.01 214.80,228.49 213.98,228.95 213.14,229.37 212.30,229.74 211.43,230.10 210.55,230.41 210.40,230.45"/>
    </edge>
    <edge id="e_83" from="n_s10" to="n_s11" priority="-1">
        <lane id="e_83_0" index="0" speed="15.00" length="36.33" shape="226.80,171.94 226.80,208.26"/>
    </edge>
    <edge id="e_84" from="n_s11" to="n_s10" priority="-1">
        <lane id="e_84_0" index="0" speed="15.00" length="36.33" shape="223.60,208.26 223.60,171.94"/>
    </edge>
    <edge id="e_85" from="n_s10" to="n_i7" priority="-1" shape="224.80,171.60 224.78,170.73 224.73,169.86 224.64,169.00 224.52,168.14 224.36,167.28 224.17,166.43 223.95,165.59 223.69,164.76 223.40,163.94 223.07,163.13 222.72,162.34 222.33,161.56 221.91,160.80 221.46,160.06 220.98,159.33 220.47,158.62 219.93,157.94 219.37,157.28 218.78,156.64 218.16,156.02 217.52,155.43 216.86,154.87 216.18,154.33 215.47,153.82 214.74,153.34 214.00,152.89 213.24,152.47 212.46,152.08 211.67,151.73 210.86,151.40 210.04,151.11 209.21,150.85 208.37,150.63 207.52,150.44 206.66,150.28 205.80,150.16 204.94,150.07 204.07,150.02 203.20,150.00">
        <lane id="e_85_0" index="0" speed="15.00" length="24.21" shape="223.20,171.64 223.18,170.79 223.14,169.99 223.05,169.19 222.94,168.40 222.79,167.60 222.62,166.81 222.41,166.03 222.17,165.27 221.90,164.51 221.60,163.76 221.27,163.02 220.91,162.30 220.53,161.60 220.11,160.92 219.66,160.24 219.19,159.58 218.69,158.96 218.17,158.34 217.63,157.75 217.05,157.17 216.46,156.63 215.84,156.11 215.22,155.61 214.56,155.14 213.88,154.69 213.20,154.27 212.50,153.89 211.78,153.53 211.04,153.20 210.29,152.90"/>
    </edge>
    <edge id="e_86" from="n_i8" to="n_m5" priority="-1">
        <lane id="e_86_0" index="0" speed="15.00" length="20.80" shape="196.00,197.60 175.20,197.60"/>
    </edge>
    <edge id="e_87" from="n_m2" to="n_i3" priority="-1">
        <lane id="e_87_0" index="0" speed="15.00" length="20.96" shape="90.64,105.20 111.60,105.20"/>
        <lane id="e_87_1" index="1" speed="15.00" length="20.96" shape="90.64,108.40 111.60,108.40"/>
    </edge>
    <edge id="e_88" from="n_i3" to="n_m2" priority="-1">
        <lane id="e_88_0" index="0" speed="15.00" length="20.96" shape="111.60,114.80 90.64,114.80"/>
        <lane id="e_88_1" index="1" speed="15.00" length="20.96" shape="111.60,111.60 90.64,111.60"/>
    </edge>
    <edge id="e_89" from="n_s14" to="n_i7" priority="-1">
        <lane id="e_89_0" index="0" speed="15.00" length="5.86" shape="190.14,148.40 196.00,148.40"/>
    </edge>
    <edge id="e_8_b" from="n_r2" to="n_r4_tmp" priority="-1" shape="36.00,16.00 36.51,16.01 37.02,16.02 37.54,16.06 38.05,16.10 38.56,16.15 39.06,16.22 39.57,16.30 40.07,16.40 40.57,16.50 41.07,16.62 41.57,16.74 42.06,16.88 42.55,17.04 43.04,17.20 43.52,17.38 43.99,17.56 44.47,17.76 44.93,17.97 45.40,18.20 45.85,18.43 46.30,18.67 46.75,18.93 47.19,19.19 47.62,19.47 48.04,19.75 48.46,20.05 48.87,20.36 49.28,20.67 49.67,21.00 50.06,21.33 50.44,21.68 50.81,22.03 51.17,22.39 51.52,22.76 51.87,23.14 52.20,23.53 52.53,23.92 52.84,24.33 53.15,24.74">
        <lane id="e_8_b_0" index="0" speed="15.00" length="2.41" shape="54.49,18.92 54.61,19.04 55.03,19.48 55.47,19.96 55.86,20.43 56.28,20.92 56.67,21.44 56.98,21.85"/>
        <lane id="e_8_b_1" index="1" speed="15.00" length="2.41" shape="53.84,23.00 54.12,23.37 54.43,23.78"/>
    </edge>
    <edge id="e_8_u" from="n_r4_tmp" to="n_r4" priority="-1" shape="57.20,37.20 57.20,37.54 57.19,37.87 57.18,38.21 57.16,38.54 57.13,38.88 57.10,39.21 57.07,39.55 57.03,39.88 56.98,40.21 56.93,40.54 56.88,40.88 56.82,41.21 56.75,41.54 56.68,41.86 56.60,42.19 56.52,42.52 56.44,42.84 56.34,43.16 56.25,43.49 56.14,43.81 56.04,44.12 55.92,44.44 55.81,44.76 55.69,45.07 55.56,45.38 55.43,45.69 55.29,46.00 55.15,46.30 55.00,46.60 54.85,46.90 54.69,47.20 54.53,47.49 54.37,47.79 54.20,48.08 54.02,48.36 53.84,48.65 53.66,48.93 53.47,49.21 53.28,49.48">
        <lane id="e_8_u_0" index="0" speed="15.00" length="14.93" shape="62.00,37.20 62.00,37.61 61.99,38.01 61.98,38.42 61.95,38.90 61.91,39.31 61.88,39.64 61.84,40.05 61.79,40.53 61.73,40.93 61.68,41.25 61.62,41.66 61.53,42.14 61.44,42.55 61.36,42.94 61.26,43.32 61.18,43.67 61.06,44.14 60.95,44.51 60.84,44.90 60.69,45.33 60.57,45.70 60.44,46.06 60.32,46.41 60.14,46.87 59.99,47.24 59.83,47.61 59.65,48.00 59.47,48.39 59.29,48.75 59.11,49.10 58.91,49.49 58.75,49.78 58.56,50.13 58.29,50.59 58.08,50.92 57.90,51.21 57.66,51.58 57.42,51.94 57.28,52.13"/>
        <lane id="e_8_u_1" index="1" speed="15.00" length="14.93" shape="58.80,37.20 58.80,37.56 58.79,37.92 58.78,38.28 58.76,38.66 58.72,39.02 58.69,39.35 58.66,39.72 58.62,40.10 58.56,40.45 58.51,40.78 58.46,41.14 58.39,41.52 58.31,41.88 58.24,42.22 58.15,42.57 58.07,42.90 57.98,43.27 57.88,43.61 57.78,43.96 57.66,44.32 57.55,44.65 57.43,44.98 57.31,45.31 57.17,45.67 57.04,46.00 56.90,46.33 56.74,46.67 56.59,47.00 56.43,47.32 56.27,47.63 56.10,47.96 55.94,48.25 55.77,48.57 55.56,48.92 55.37,49.21 55.19,49.50 54.99,49.81 54.79,50.12 54.66,50.29"/>
    </edge>
    <edge id="e_9" from="n_r4" to="n_r3" priority="-1" shape="53.28,49.48 53.10,49.73 52.92,49.98 52.73,50.22 52.54,50.46 52.34,50.70 52.15,50.94 51.95,51.17 51.74,51.40 51.53,51.63 51.32,51.85 51.11,52.07 50.89,52.29 50.67,52.50 50.45,52.72 50.22,52.92 49.99,53.13 49.76,53.33 49.52,53.53 49.28,53.72 49.04,53.91 48.80,54.10 48.55,54.28 48.30,54.46 48.05,54.64 47.80,54.82 47.54,54.98 47.28,55.15 47.02,55.31 46.75,55.47 46.49,55.62 46.22,55.77 45.95,55.92 45.68,56.06 45.40,56.20 45.12,56.34 44.85,56.47 44.56,56.59 44.28,56.72 44.00,56.83">
        <lane id="e_9_0" index="0" speed="15.00" length="13.70" shape="57.10,52.39 57.00,52.53 56.75,52.87 56.49,53.20 56.27,53.49 56.07,53.73 55.84,54.01 55.53,54.36 55.28,54.64 55.04,54.91 54.79,55.16 54.54,55.42 54.24,55.72 54.02,55.93 53.73,56.23 53.41,56.50 53.18,56.71 52.87,56.99 52.55,57.26 52.26,57.48 52.02,57.67 51.69,57.93 51.35,58.18 51.10,58.36 50.85,58.54 50.46,58.81 50.11,59.03 49.85,59.20 49.50,59.42 49.17,59.61 48.85,59.80 48.55,59.97 48.22,60.15 47.86,60.34 47.55,60.49 47.24,60.65 46.81,60.85 46.49,60.99 46.17,61.13 45.76,61.30"/>
        <lane id="e_9_1" index="1" speed="15.00" length="13.70" shape="54.50,50.52 54.40,50.66 54.20,50.94 53.98,51.21 53.78,51.47 53.58,51.71 53.38,51.96 53.14,52.23 52.92,52.48 52.70,52.72 52.48,52.95 52.25,53.19 52.01,53.43 51.79,53.64 51.54,53.89 51.28,54.11 51.05,54.32 50.80,54.55 50.53,54.77 50.27,54.97 50.03,55.16 49.76,55.38 49.48,55.58 49.23,55.76 48.98,55.94 48.69,56.15 48.40,56.33 48.14,56.50 47.85,56.68 47.56,56.85 47.28,57.01 47.00,57.17 46.71,57.33 46.41,57.49 46.12,57.63 45.83,57.78 45.50,57.93 45.20,58.06 44.91,58.19 44.58,58.32"/>
    </edge>
    <edge id="e_90" from="n_i7" to="n_s14" priority="-1">
        <lane id="e_90_0" index="0" speed="15.00" length="5.86" shape="196.00,151.60 190.14,151.60"/>
    </edge>
    <edge id="e_91" from="n_r5" to="n_r7" priority="-1" shape="180.73,41.03 180.99,40.09 181.29,39.17 181.63,38.26 182.01,37.36 182.42,36.48 182.87,35.62 183.36,34.78 183.88,33.96 184.43,33.16 185.02,32.39 185.64,31.64 186.29,30.92 186.97,30.22 187.68,29.56 188.41,28.92 189.17,28.32 189.96,27.75 190.77,27.21 191.60,26.71 192.45,26.24 193.32,25.81 194.21,25.41 195.11,25.06 196.03,24.74 196.96,24.46 197.90,24.21 198.85,24.01 199.81,23.85 200.77,23.73 201.74,23.65 202.71,23.60 203.69,23.60 204.66,23.65 205.62,23.73 206.59,23.85 207.55,24.01 208.50,24.21 209.44,24.46 210.37,24.74">
        <lane id="e_91_0" index="0" speed="15.00" length="6.78" shape="182.46,28.00 182.79,27.64 183.61,26.79 184.46,26.00 185.34,25.23 186.28,24.49 187.22,23.81 188.20,23.16 189.20,22.55 189.73,22.26"/>
        <lane id="e_91_1" index="1" speed="15.00" length="6.78" shape="185.85,29.08 186.61,28.37 187.39,27.69 188.21,27.04 189.13,26.38"/>
    </edge>
    <edge id="e_92" from="n_r3" to="n_r1" priority="-1" shape="44.00,56.83 43.63,56.98 43.27,57.12 42.90,57.25 42.52,57.37 42.15,57.49 41.77,57.60 41.39,57.70 41.01,57.80 40.63,57.89 40.24,57.97 39.86,58.05 39.47,58.11 39.08,58.17 38.70,58.23 38.31,58.27 37.92,58.31 37.52,58.34 37.13,58.37 36.74,58.39 36.35,58.40 35.95,58.40 35.56,58.40 35.17,58.38 34.78,58.36 34.38,58.34 33.99,58.30 33.60,58.26 33.21,58.22 32.82,58.16 32.43,58.10 32.05,58.03 31.66,57.95 31.28,57.87 30.90,57.78 30.52,57.68 30.14,57.57 29.76,57.46 29.39,57.34 29.02,57.22">
        <lane id="e_92_0" index="0" speed="15.00" length="9.12" shape="37.70,63.14 37.44,63.16 36.92,63.19 36.41,63.20 35.95,63.20 35.44,63.20 34.92,63.17 34.54,63.15 34.02,63.13 33.50,63.07 33.11,63.03 32.60,62.98 32.09,62.90 31.63,62.83 31.13,62.74 30.68,62.65 30.23,62.55 29.74,62.44 29.24,62.31 28.81,62.18 28.35,62.05 27.91,61.91 27.54,61.79"/>
        <lane id="e_92_1" index="1" speed="15.00" length="9.12" shape="36.31,60.00 35.95,60.00 35.52,60.00 35.09,59.98 34.70,59.96 34.26,59.94 33.83,59.89 33.44,59.85 33.01,59.81 32.58,59.74 32.16,59.68 31.74,59.60 31.33,59.52 30.93,59.43 30.51,59.33 30.09,59.22 29.70,59.11 29.29,58.99 28.90,58.86 28.53,58.74"/>
    </edge>
    <edge id="e_93" from="n_s7_l" to="n_s7_r" priority="-1">
        <lane id="e_93_0" index="0" speed="15.00" length="13.88" shape="141.98,11.20 155.86,11.20"/>
        <lane id="e_93_1" index="1" speed="15.00" length="13.88" shape="141.98,14.40 155.86,14.40"/>
    </edge>
    <edge id="e_94" from="n_s7_r" to="n_s7_l" priority="-1">
        <lane id="e_94_0" index="0" speed="15.00" length="13.88" shape="155.86,20.80 141.98,20.80"/>
        <lane id="e_94_1" index="1" speed="15.00" length="13.88" shape="155.86,17.60 141.98,17.60"/>
    </edge>

    <junction id="n_b1" type="priority" x="26.00" y="148.00" incLanes="e_4_0 e_4_1 e_12_0 e_12_1" intLanes=":n_b1_0_0 :n_b1_0_1 :n_b1_6_0 :n_b1_3_0 :n_b1_4_0 :n_b1_4_1" shape="19.60,159.84 32.40,159.84 32.53,159.16 32.69,159.01 32.92,158.97 33.22,159.06 33.57,159.28 37.99,158.17 34.88,156.32 33.80,155.34 33.02,154.34 32.56,153.30 32.40,152.23 19.60,152.23">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="111000" foes="111000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="n_b2" type="priority" x="26.00" y="168.00" incLanes="e_5_0 e_13_0 e_13_1" intLanes=":n_b2_0_0 :n_b2_0_1 :n_b2_2_0 :n_b2_2_1" shape="22.80,172.00 29.20,172.00 30.03,168.97 31.57,167.03 32.16,165.79 32.40,164.00 19.60,164.00 20.43,167.03 21.97,168.97 22.56,170.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="n_b3" type="priority" x="122.00" y="150.00" incLanes="e_43_0 e_43_1 e_40_0 e_40_1" intLanes=":n_b3_0_0 :n_b3_0_1 :n_b3_2_0 :n_b3_2_1" shape="115.60,150.00 128.40,150.00 115.60,150.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n_b4" type="priority" x="122.00" y="168.00" incLanes="e_45_0 e_42_0 e_42_1" intLanes=":n_b4_0_0 :n_b4_0_1 :n_b4_2_0 :n_b4_2_1" shape="118.80,172.00 125.20,172.00 126.03,168.97 127.57,167.03 128.16,165.79 128.40,164.00 115.60,164.00 116.43,167.03 117.97,168.97 118.56,170.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="n_b5" type="priority" x="164.00" y="110.00" incLanes="e_61_0 e_61_1 e_50_0 e_50_1" intLanes=":n_b5_0_0 :n_b5_0_1 :n_b5_2_0 :n_b5_2_1" shape="164.00,116.40 164.00,103.60 164.00,116.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n_b6" type="priority" x="182.00" y="110.00" incLanes="e_70_0 e_60_0 e_60_1" intLanes=":n_b6_0_0 :n_b6_0_1 :n_b6_2_0 :n_b6_2_1" shape="186.00,113.20 186.00,106.80 182.97,105.97 181.03,104.43 179.79,103.84 178.00,103.60 178.00,116.40 181.03,115.57 182.97,114.03 184.21,113.44">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="n_i1" type="priority" x="26.00" y="110.00" incLanes="e_3_0 e_3_1 e_26_0 e_26_1 e_11_0 e_11_1" intLanes=":n_i1_0_0 :n_i1_0_1 :n_i1_8_0 :n_i1_3_0 :n_i1_4_0 :n_i1_5_0 :n_i1_6_0 :n_i1_6_1" shape="19.60,120.40 32.40,120.40 32.84,118.18 33.40,117.40 34.18,116.84 35.18,116.51 36.40,116.40 36.40,103.60 34.18,103.16 33.40,102.60 32.84,101.82 32.51,100.82 32.40,99.60 19.60,99.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n_i2" type="priority" x="26.00" y="196.00" incLanes="e_6_0 e_23_0 e_14_0" intLanes=":n_i2_0_0 :n_i2_6_0 :n_i2_2_0 :n_i2_3_0 :n_i2_4_0 :n_i2_5_0" shape="22.80,203.20 29.20,203.20 29.64,200.98 30.20,200.20 30.98,199.64 31.98,199.31 33.20,199.20 33.20,192.80 30.98,192.36 30.20,191.80 29.64,191.02 29.31,190.02 29.20,188.80 22.80,188.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n_i3" type="priority" x="122.00" y="110.00" incLanes="e_41_0 e_41_1 e_54_0 e_54_1 e_38_0 e_38_1 e_87_0 e_87_1" intLanes=":n_i3_0_0 :n_i3_1_0 :n_i3_1_1 :n_i3_16_0 :n_i3_4_0 :n_i3_5_0 :n_i3_5_1 :n_i3_7_0 :n_i3_8_0 :n_i3_9_0 :n_i3_9_1 :n_i3_17_0 :n_i3_12_0 :n_i3_13_0 :n_i3_13_1 :n_i3_15_0" shape="115.60,120.40 128.40,120.40 128.84,118.18 129.40,117.40 130.18,116.84 131.18,116.51 132.40,116.40 132.40,103.60 130.18,103.16 129.40,102.60 128.84,101.82 128.51,100.82 128.40,99.60 115.60,99.60 115.16,101.82 114.60,102.60 113.82,103.16 112.82,103.49 111.60,103.60 111.60,116.40 113.82,116.84 114.60,117.40 115.16,118.18 115.49,119.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="n_i4" type="priority" x="122.00" y="196.00" incLanes="e_47_0 e_59_0 e_44_0 e_33_0" intLanes=":n_i4_0_0 :n_i4_1_0 :n_i4_12_0 :n_i4_3_0 :n_i4_4_0 :n_i4_5_0 :n_i4_6_0 :n_i4_7_0 :n_i4_13_0 :n_i4_9_0 :n_i4_10_0 :n_i4_11_0" shape="118.80,203.20 125.20,203.20 125.64,200.98 126.20,200.20 126.98,199.64 127.98,199.31 129.20,199.20 129.20,192.80 126.98,192.36 126.20,191.80 125.64,191.02 125.31,190.02 125.20,188.80 118.80,188.80 118.36,191.02 117.80,191.80 117.02,192.36 116.02,192.69 114.80,192.80 114.80,199.20 117.02,199.64 117.80,200.20 118.36,200.98 118.69,201.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n_i5" type="priority" x="122.00" y="230.00" incLanes="e_79_0 e_46_0 e_20_0" intLanes=":n_i5_0_0 :n_i5_6_0 :n_i5_2_0 :n_i5_3_0 :n_i5_4_0 :n_i5_5_0" shape="129.20,233.20 129.20,226.80 126.98,226.36 126.20,225.80 125.64,225.02 125.31,224.02 125.20,222.80 118.80,222.80 118.36,225.02 117.80,225.80 117.02,226.36 116.02,226.69 114.80,226.80 114.80,233.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n_i6" type="priority" x="203.20" y="110.00" incLanes="e_74_0 e_71_0 e_69_0" intLanes=":n_i6_0_0 :n_i6_1_0 :n_i6_2_0 :n_i6_6_0 :n_i6_4_0 :n_i6_5_0" shape="200.00,117.20 206.40,117.20 206.40,102.80 200.00,102.80 199.56,105.02 199.00,105.80 198.22,106.36 197.22,106.69 196.00,106.80 196.00,113.20 198.22,113.64 199.00,114.20 199.56,114.98 199.89,115.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n_i7" type="priority" x="203.20" y="150.00" incLanes="e_76_0 e_85_0 e_73_0 e_89_0" intLanes=":n_i7_0_0 :n_i7_1_0 :n_i7_12_0 :n_i7_3_0 :n_i7_4_0 :n_i7_5_0 :n_i7_6_0 :n_i7_7_0 :n_i7_13_0 :n_i7_9_0 :n_i7_10_0 :n_i7_11_0" shape="200.00,157.49 206.40,157.49 206.83,155.19 207.36,154.54 208.10,154.22 209.06,154.24 210.23,154.60 210.46,147.89 208.20,146.76 207.41,145.98 206.85,145.06 206.51,144.00 206.40,142.80 200.00,142.80 199.56,145.02 199.00,145.80 198.22,146.36 197.22,146.69 196.00,146.80 196.00,153.20 198.22,153.68 199.00,154.27 199.56,155.10 199.89,156.18">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n_i8" type="priority" x="203.20" y="196.00" incLanes="e_78_0 e_75_0 e_58_0" intLanes=":n_i8_0_0 :n_i8_1_0 :n_i8_2_0 :n_i8_6_0 :n_i8_4_0 :n_i8_5_0" shape="200.00,203.20 206.40,203.20 206.40,188.80 200.00,188.80 199.56,191.02 199.00,191.80 198.22,192.36 197.22,192.69 196.00,192.80 196.00,199.20 198.22,199.64 199.00,200.20 199.56,200.98 199.89,201.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n_i9" type="priority" x="203.20" y="230.00" incLanes="e_82_0 e_77_0 e_48_0" intLanes=":n_i9_0_0 :n_i9_6_0 :n_i9_2_0 :n_i9_3_0 :n_i9_4_0 :n_i9_5_0" shape="210.45,232.11 210.23,225.40 208.10,225.78 207.36,225.46 206.83,224.81 206.51,223.83 206.40,222.51 200.00,222.51 199.56,224.90 199.00,225.73 198.22,226.32 197.22,226.68 196.00,226.80 196.00,233.20 199.11,233.27 201.43,233.40 203.35,233.47 205.24,233.36 207.48,232.95">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n_m1_b" type="priority" x="73.20" y="16.00" incLanes="e_17_0 e_17_1" intLanes=":n_m1_b_0_0 :n_m1_b_0_1" shape="73.20,16.00 73.20,9.60 73.20,16.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_m1_u" type="priority" x="73.20" y="16.00" incLanes="e_32_0 e_29_u_0 e_29_u_1" intLanes=":n_m1_u_0_0 :n_m1_u_1_0 :n_m1_u_1_1" shape="89.83,30.32 91.40,25.69 90.81,23.86 90.95,23.22 91.39,22.77 92.12,22.49 93.14,22.40 93.14,16.00 75.60,16.00 75.59,22.40 79.37,22.64 82.59,23.31 85.24,24.41 87.33,25.95 88.87,27.92">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="n_m2" type="priority" x="78.40" y="110.00" incLanes="e_88_0 e_88_1 e_25_0 e_25_1" intLanes=":n_m2_0_0 :n_m2_0_1 :n_m2_6_0 :n_m2_3_0 :n_m2_4_0 :n_m2_4_1" shape="90.64,116.40 90.64,103.60 89.95,103.47 89.79,103.31 89.76,103.08 89.85,102.78 90.07,102.42 88.97,98.03 87.16,101.16 86.20,102.23 85.19,102.99 84.13,103.45 83.02,103.60 83.02,116.40">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="111000" foes="111000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="n_m3" type="priority" x="87.20" y="196.00" incLanes="e_34_0 e_24_0 e_22_0" intLanes=":n_m3_0_0 :n_m3_1_0 :n_m3_2_0 :n_m3_3_0" shape="86.74,199.20 86.74,192.80 84.09,192.67 81.66,192.27 79.45,191.60 77.46,190.67 75.68,189.47 74.12,188.00 73.63,191.91 74.03,192.38 74.06,192.56 73.96,192.69 73.72,192.77 73.34,192.80 73.34,199.20">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="n_m4" type="priority" x="100.00" y="16.00" incLanes="e_37_0 e_37_1 e_51_0 e_51_1 e_28_b_0 e_28_b_1" intLanes=":n_m4_0_0 :n_m4_0_1 :n_m4_2_0 :n_m4_2_1 :n_m4_4_0 :n_m4_4_1" shape="115.48,32.71 118.47,23.58 118.16,22.92 118.19,22.69 118.35,22.53 118.63,22.43 119.04,22.40 119.04,9.60 102.02,9.60 102.02,22.40 105.69,22.69 108.79,23.55 111.32,24.98 113.27,26.98 114.66,29.56">
        <request index="0" response="001100" foes="001100" cont="0"/>
        <request index="1" response="001100" foes="001100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="n_m5" type="priority" x="168.00" y="196.00" incLanes="e_86_0 e_57_0 e_49_0" intLanes=":n_m5_0_0 :n_m5_6_0 :n_m5_2_0 :n_m5_3_0 :n_m5_4_0 :n_m5_5_0" shape="175.20,199.20 175.20,192.80 172.98,192.36 172.20,191.80 171.64,191.02 171.31,190.02 171.20,188.80 164.80,188.80 164.36,191.02 163.80,191.80 163.02,192.36 162.02,192.69 160.80,192.80 160.80,199.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n_r1" type="priority" x="12.00" y="46.00" incLanes="e_1_0 e_1_1 e_92_0 e_92_1" intLanes=":n_r1_0_0 :n_r1_0_1 :n_r1_2_0 :n_r1_2_1" shape="19.31,67.47 25.23,64.08 25.31,63.32 25.55,63.15 25.92,63.09 26.42,63.14 27.05,63.31 29.02,57.22 26.38,56.33 24.42,55.52 22.91,54.61 21.62,53.43 20.30,51.78 18.72,49.48 13.39,53.03 15.25,55.82 16.60,57.94 17.56,59.79 18.24,61.74 18.79,64.17">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="n_r2" type="priority" x="36.00" y="16.00" incLanes="e_7_0 e_7_1" intLanes=":n_r2_0_0 :n_r2_1_0 :n_r2_1_1" shape="53.49,25.19 54.79,16.99 54.38,16.44 54.37,16.25 54.50,16.11 54.76,16.03 55.17,16.00 55.17,9.60 34.34,9.65 34.50,16.06">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n_r3" type="priority" x="38.00" y="58.00" incLanes="e_9_0 e_9_1" intLanes=":n_r3_0_0 :n_r3_1_0 :n_r3_1_1" shape="46.35,62.78 44.00,56.83 41.00,57.98 39.91,58.28 38.79,58.43 37.43,58.46 35.60,58.40 38.99,66.06">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n_r4" type="priority" x="52.00" y="45.20" incLanes="e_8_u_0 e_8_u_1" intLanes=":n_r4_0_0 :n_r4_0_1" shape="58.59,53.06 53.36,49.37 53.20,49.59 58.40,53.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_r4_tmp" type="priority" x="56.05" y="25.14" incLanes="e_21_0 e_21_1 e_8_b_0 e_8_b_1" intLanes=":n_r4_tmp_0_0 :n_r4_tmp_0_1 :n_r4_tmp_2_0 :n_r4_tmp_2_1" shape="57.20,37.20 63.60,37.20 63.66,34.31 63.82,31.85 64.08,29.81 64.45,28.20 64.92,27.01 65.48,26.26 60.95,21.72 60.10,22.11 59.66,22.05 59.20,21.83 58.73,21.44 58.26,20.88 53.15,24.74 54.82,27.02 55.96,28.84 56.66,30.47 57.03,32.22 57.17,34.36">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="n_r5" type="priority" x="182.00" y="46.00" incLanes="e_66_0 e_66_1" intLanes=":n_r5_0_0 :n_r5_1_0 :n_r5_1_1" shape="187.60,29.63 180.79,27.47 180.17,27.92 179.88,27.97 179.59,27.89 179.32,27.68 179.05,27.35 171.45,28.07 172.81,29.68 173.82,31.43 174.49,33.33 174.81,35.38 174.79,37.57 174.42,39.91 180.66,41.32 181.35,38.47 182.02,36.37 182.83,34.72 183.92,33.24 185.47,31.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n_r6" type="priority" x="194.00" y="64.00" incLanes="e_68_0 e_65_0 e_65_1" intLanes=":n_r6_0_0 :n_r6_1_0 :n_r6_1_1" shape="197.52,81.25 199.97,79.11 199.37,77.50 199.49,76.96 199.88,76.58 200.55,76.38 201.60,76.36 203.87,69.99 200.93,70.04 198.71,69.94 196.89,69.61 195.16,68.96 193.21,67.90 190.71,66.34 188.29,72.36 190.67,73.76 192.45,74.86 193.82,75.91 194.99,77.16 196.15,78.85">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n_r7" type="priority" x="204.00" y="25.60" incLanes="e_53_0 e_53_1 e_91_0 e_91_1" intLanes=":n_r7_0_0 :n_r7_0_1 :n_r7_2_0 :n_r7_2_1" shape="209.14,24.39 209.38,17.86 192.03,13.26 189.91,19.35 190.55,19.59 190.65,19.74 190.59,19.91 190.38,20.10 190.02,20.31 188.80,28.61 191.88,26.51 195.08,24.97 198.41,23.98 201.86,23.56 205.44,23.69">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="n_r8" type="priority" x="214.00" y="64.00" incLanes="e_64_0 e_64_1" intLanes=":n_r8_0_0 :n_r8_1_0 :n_r8_1_1" shape="214.63,74.09 212.70,67.95 210.39,69.02 208.61,69.70 207.07,70.06 205.48,70.17 203.55,70.09 201.01,69.89 202.57,76.39 204.41,76.82 204.93,77.30 205.19,77.96 205.17,78.81 204.89,79.84 207.30,82.76 208.02,80.71 208.94,78.91 210.06,77.34 211.38,76.02 212.90,74.94">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n_s1" type="priority" x="26.00" y="72.00" incLanes="e_2_0 e_2_1 e_10_0 e_10_1" intLanes=":n_s1_0_0 :n_s1_0_1 :n_s1_2_0 :n_s1_2_1" shape="19.60,73.94 32.40,73.94 32.51,73.20 32.64,72.96 32.80,72.72 32.97,72.43 33.16,72.03 19.60,72.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n_s10" type="priority" x="225.20" y="172.00" incLanes="e_84_0 e_80_0" intLanes=":n_s10_0_0 :n_s10_1_0" shape="222.00,171.94 228.40,171.94 228.00,171.53 221.60,171.67">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s11" type="priority" x="225.20" y="208.40" incLanes="e_83_0 e_81_0" intLanes=":n_s11_0_0 :n_s11_1_0" shape="228.40,208.26 222.00,208.26 221.60,208.46 228.00,208.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s12" type="priority" x="26.00" y="210.00" incLanes="e_27_0 e_15_0" intLanes=":n_s12_0_0 :n_s12_1_0" shape="22.82,209.41 29.22,209.27 29.20,209.06 22.80,209.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s13" type="priority" x="48.00" y="230.00" incLanes="e_35_0 e_16_0" intLanes=":n_s13_0_0 :n_s13_1_0" shape="47.94,233.20 47.94,226.80 47.68,226.80 47.53,233.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s14" type="priority" x="190.00" y="150.00" incLanes="e_90_0 e_56_0" intLanes=":n_s14_0_0 :n_s14_1_0" shape="190.14,153.20 190.14,146.80 189.79,146.80 189.93,153.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s2" type="priority" x="54.00" y="162.80" incLanes="e_18_0" intLanes=":n_s2_0_0" shape="46.81,162.87 46.48,159.69 46.16,159.49 46.59,162.66">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n_s3" type="priority" x="66.80" y="180.80" incLanes="e_19_0" intLanes=":n_s3_0_0" shape="66.91,179.64 70.13,179.56 70.05,179.36 69.95,179.23 69.91,179.15 69.89,179.03 66.67,179.11 66.75,179.32 66.85,179.44 66.89,179.52">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n_s4" type="priority" x="93.60" y="45.60" incLanes="e_31_0" intLanes=":n_s4_0_0" shape="90.40,40.15 93.60,40.15 93.60,34.40 90.40,34.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n_s5" type="priority" x="93.60" y="79.20" incLanes="e_30_0" intLanes=":n_s5_0_0" shape="93.60,85.25 90.40,85.25 90.40,91.51 93.60,91.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n_s6" type="priority" x="122.00" y="46.00" incLanes="e_39_0 e_39_1 e_52_0 e_52_1" intLanes=":n_s6_0_0 :n_s6_0_1 :n_s6_2_0 :n_s6_2_1" shape="115.60,40.18 128.40,40.18 128.41,34.24 115.60,34.57">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n_s7_l" type="priority" x="140.40" y="16.00" incLanes="e_94_0 e_94_1 e_36_0 e_36_1" intLanes=":n_s7_l_0_0 :n_s7_l_1_0 :n_s7_l_1_1 :n_s7_l_3_0 :n_s7_l_3_1" shape="141.98,22.40 141.98,9.60 124.96,9.60 124.96,22.40 125.65,22.53 125.81,22.69 125.84,22.92 125.75,23.22 125.53,23.58 128.52,32.71 129.34,29.56 130.73,26.98 132.68,24.98 135.21,23.55 138.31,22.69">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="n_s7_r" type="priority" x="158.00" y="16.00" incLanes="e_63_0 e_63_1 e_93_0 e_93_1" intLanes=":n_s7_r_0_0 :n_s7_r_0_1 :n_s7_r_2_0 :n_s7_r_2_1" shape="156.33,22.37 156.07,9.61 155.86,9.60 155.86,22.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n_s8" type="priority" x="168.00" y="172.00" incLanes="e_55_0 e_62_0" intLanes=":n_s8_0_0 :n_s8_1_0" shape="164.80,171.94 171.20,171.94 171.60,171.68 165.20,171.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n_s9" type="priority" x="203.20" y="88.80" incLanes="e_72_0 e_67_0" intLanes=":n_s9_0_0 :n_s9_1_0" shape="200.00,89.95 206.40,89.95 206.39,89.70 199.96,89.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":n_b1_6_0" type="internal" x="25.04" y="157.15" incLanes=":n_b1_2_0 e_12_0 e_12_1" intLanes=":n_b1_3_0 :n_b1_4_0 :n_b1_4_1"/>
    <junction id=":n_i1_8_0" type="internal" x="25.11" y="115.44" incLanes=":n_i1_2_0 e_11_0 e_11_1" intLanes=":n_i1_4_0 :n_i1_6_0 :n_i1_6_1"/>
    <junction id=":n_i2_6_0" type="internal" x="25.04" y="199.20" incLanes=":n_i2_1_0 e_14_0" intLanes=":n_i2_3_0 :n_i2_4_0 :n_i2_5_0"/>
    <junction id=":n_i3_16_0" type="internal" x="121.11" y="115.44" incLanes=":n_i3_3_0 e_38_0 e_38_1" intLanes=":n_i3_5_0 :n_i3_5_1 :n_i3_7_0 :n_i3_8_0 :n_i3_9_0 :n_i3_9_1 :n_i3_13_0 :n_i3_13_1 :n_i3_15_0"/>
    <junction id=":n_i3_17_0" type="internal" x="122.89" y="104.56" incLanes=":n_i3_11_0 e_41_0 e_41_1" intLanes=":n_i3_0_0 :n_i3_1_0 :n_i3_1_1 :n_i3_5_0 :n_i3_5_1 :n_i3_7_0 :n_i3_13_0 :n_i3_13_1 :n_i3_15_0"/>
    <junction id=":n_i4_12_0" type="internal" x="121.04" y="199.20" incLanes=":n_i4_2_0 e_44_0" intLanes=":n_i4_4_0 :n_i4_5_0 :n_i4_6_0 :n_i4_7_0 :n_i4_10_0 :n_i4_11_0"/>
    <junction id=":n_i4_13_0" type="internal" x="122.96" y="192.80" incLanes=":n_i4_8_0 e_47_0" intLanes=":n_i4_0_0 :n_i4_1_0 :n_i4_4_0 :n_i4_5_0 :n_i4_10_0 :n_i4_11_0"/>
    <junction id=":n_i5_6_0" type="internal" x="125.20" y="230.96" incLanes=":n_i5_1_0 e_20_0" intLanes=":n_i5_3_0 :n_i5_4_0 :n_i5_5_0"/>
    <junction id=":n_i6_6_0" type="internal" x="204.16" y="106.80" incLanes=":n_i6_3_0 e_74_0" intLanes=":n_i6_0_0 :n_i6_1_0 :n_i6_5_0"/>
    <junction id=":n_i7_12_0" type="internal" x="203.20" y="153.42" incLanes=":n_i7_2_0 e_73_0" intLanes=":n_i7_4_0 :n_i7_5_0 :n_i7_6_0 :n_i7_7_0 :n_i7_10_0 :n_i7_11_0"/>
    <junction id=":n_i7_13_0" type="internal" x="203.51" y="146.61" incLanes=":n_i7_8_0 e_76_0" intLanes=":n_i7_0_0 :n_i7_1_0 :n_i7_4_0 :n_i7_5_0 :n_i7_10_0 :n_i7_11_0"/>
    <junction id=":n_i8_6_0" type="internal" x="204.16" y="192.80" incLanes=":n_i8_3_0 e_78_0" intLanes=":n_i8_0_0 :n_i8_1_0 :n_i8_5_0"/>
    <junction id=":n_i9_6_0" type="internal" x="206.12" y="230.81" incLanes=":n_i9_1_0 e_48_0" intLanes=":n_i9_3_0 :n_i9_4_0 :n_i9_5_0"/>
    <junction id=":n_m2_6_0" type="internal" x="87.81" y="110.96" incLanes=":n_m2_2_0 e_25_0 e_25_1" intLanes=":n_m2_3_0 :n_m2_4_0 :n_m2_4_1"/>
    <junction id=":n_m5_6_0" type="internal" x="171.20" y="196.96" incLanes=":n_m5_1_0 e_49_0" intLanes=":n_m5_3_0 :n_m5_4_0 :n_m5_5_0"/>

    <connection from="e_1" to="e_7" fromLane="0" toLane="0" via=":n_r1_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="e_1" to="e_7" fromLane="1" toLane="1" via=":n_r1_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="e_10" to="e_11" fromLane="0" toLane="0" via=":n_s1_2_0" dir="s" state="M"/>
    <connection from="e_10" to="e_11" fromLane="1" toLane="1" via=":n_s1_2_1" dir="s" state="M"/>
    <connection from="e_11" to="e_25" fromLane="0" toLane="0" via=":n_i1_5_0" dir="r" state="M"/>
    <connection from="e_11" to="e_12" fromLane="0" toLane="0" via=":n_i1_6_0" dir="s" state="M"/>
    <connection from="e_11" to="e_12" fromLane="1" toLane="1" via=":n_i1_6_1" dir="s" state="M"/>
    <connection from="e_12" to="e_18" fromLane="0" toLane="0" via=":n_b1_3_0" dir="s" state="M"/>
    <connection from="e_12" to="e_13" fromLane="0" toLane="0" via=":n_b1_4_0" dir="s" state="M"/>
    <connection from="e_12" to="e_13" fromLane="1" toLane="1" via=":n_b1_4_1" dir="s" state="M"/>
    <connection from="e_13" to="e_14" fromLane="0" toLane="0" via=":n_b2_2_0" dir="s" state="m"/>
    <connection from="e_13" to="e_14" fromLane="1" toLane="0" via=":n_b2_2_1" dir="s" state="M"/>
    <connection from="e_14" to="e_22" fromLane="0" toLane="0" via=":n_i2_4_0" dir="r" state="M"/>
    <connection from="e_14" to="e_15" fromLane="0" toLane="0" via=":n_i2_5_0" dir="s" state="M"/>
    <connection from="e_15" to="e_16" fromLane="0" toLane="0" via=":n_s12_1_0" dir="s" state="M"/>
    <connection from="e_16" to="e_20" fromLane="0" toLane="0" via=":n_s13_1_0" dir="s" state="M"/>
    <connection from="e_17" to="e_28_b" fromLane="0" toLane="0" via=":n_m1_b_0_0" dir="s" state="M"/>
    <connection from="e_17" to="e_28_b" fromLane="1" toLane="1" via=":n_m1_b_0_1" dir="s" state="M"/>
    <connection from="e_18" to="e_19" fromLane="0" toLane="0" via=":n_s2_0_0" dir="s" state="M"/>
    <connection from="e_19" to="e_24" fromLane="0" toLane="0" via=":n_s3_0_0" dir="s" state="M"/>
    <connection from="e_2" to="e_1" fromLane="0" toLane="0" via=":n_s1_0_0" dir="s" state="M"/>
    <connection from="e_2" to="e_1" fromLane="1" toLane="1" via=":n_s1_0_1" dir="s" state="M"/>
    <connection from="e_20" to="e_47" fromLane="0" toLane="0" via=":n_i5_4_0" dir="r" state="M"/>
    <connection from="e_20" to="e_48" fromLane="0" toLane="0" via=":n_i5_5_0" dir="s" state="M"/>
    <connection from="e_21" to="e_8_u" fromLane="0" toLane="0" via=":n_r4_tmp_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e_21" to="e_8_u" fromLane="1" toLane="1" via=":n_r4_tmp_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e_22" to="e_33" fromLane="0" toLane="0" via=":n_m3_3_0" dir="s" state="M"/>
    <connection from="e_23" to="e_15" fromLane="0" toLane="0" via=":n_i2_2_0" dir="r" state="m"/>
    <connection from="e_23" to="e_5" fromLane="0" toLane="0" via=":n_i2_3_0" dir="l" state="m"/>
    <connection from="e_24" to="e_33" fromLane="0" toLane="0" via=":n_m3_1_0" dir="s" state="m"/>
    <connection from="e_24" to="e_23" fromLane="0" toLane="0" via=":n_m3_2_0" dir="l" state="m"/>
    <connection from="e_25" to="e_30" fromLane="0" toLane="0" via=":n_m2_3_0" dir="s" state="M"/>
    <connection from="e_25" to="e_87" fromLane="0" toLane="0" via=":n_m2_4_0" dir="s" state="M"/>
    <connection from="e_25" to="e_87" fromLane="1" toLane="1" via=":n_m2_4_1" dir="s" state="M"/>
    <connection from="e_26" to="e_12" fromLane="0" toLane="0" via=":n_i1_3_0" dir="r" state="m"/>
    <connection from="e_26" to="e_2" fromLane="1" toLane="1" via=":n_i1_4_0" dir="l" state="m"/>
    <connection from="e_27" to="e_6" fromLane="0" toLane="0" via=":n_s12_0_0" dir="s" state="M"/>
    <connection from="e_28_b" to="e_36" fromLane="0" toLane="0" via=":n_m4_4_0" dir="s" state="M"/>
    <connection from="e_28_b" to="e_36" fromLane="1" toLane="1" via=":n_m4_4_1" dir="s" state="M"/>
    <connection from="e_29_u" to="e_21" fromLane="0" toLane="0" via=":n_m1_u_1_0" dir="s" state="M"/>
    <connection from="e_29_u" to="e_21" fromLane="1" toLane="1" via=":n_m1_u_1_1" dir="s" state="M"/>
    <connection from="e_3" to="e_2" fromLane="0" toLane="0" via=":n_i1_0_0" dir="s" state="M"/>
    <connection from="e_3" to="e_2" fromLane="1" toLane="1" via=":n_i1_0_1" dir="s" state="M"/>
    <connection from="e_3" to="e_25" fromLane="1" toLane="1" via=":n_i1_2_0" dir="l" state="m"/>
    <connection from="e_30" to="e_31" fromLane="0" toLane="0" via=":n_s5_0_0" dir="s" state="M"/>
    <connection from="e_31" to="e_32" fromLane="0" toLane="0" via=":n_s4_0_0" dir="s" state="M"/>
    <connection from="e_32" to="e_21" fromLane="0" toLane="0" via=":n_m1_u_0_0" dir="s" state="m"/>
    <connection from="e_33" to="e_45" fromLane="0" toLane="0" via=":n_i4_9_0" dir="r" state="m"/>
    <connection from="e_33" to="e_49" fromLane="0" toLane="0" via=":n_i4_10_0" dir="s" state="m"/>
    <connection from="e_33" to="e_46" fromLane="0" toLane="0" via=":n_i4_11_0" dir="l" state="m"/>
    <connection from="e_34" to="e_23" fromLane="0" toLane="0" via=":n_m3_0_0" dir="s" state="M"/>
    <connection from="e_35" to="e_27" fromLane="0" toLane="0" via=":n_s13_0_0" dir="s" state="M"/>
    <connection from="e_36" to="e_93" fromLane="0" toLane="0" via=":n_s7_l_3_0" dir="s" state="M"/>
    <connection from="e_36" to="e_93" fromLane="1" toLane="1" via=":n_s7_l_3_1" dir="s" state="M"/>
    <connection from="e_37" to="e_29_u" fromLane="0" toLane="0" via=":n_m4_0_0" dir="s" state="m"/>
    <connection from="e_37" to="e_29_u" fromLane="1" toLane="1" via=":n_m4_0_1" dir="s" state="m"/>
    <connection from="e_38" to="e_50" fromLane="0" toLane="0" via=":n_i3_8_0" dir="r" state="M"/>
    <connection from="e_38" to="e_40" fromLane="0" toLane="0" via=":n_i3_9_0" dir="s" state="M"/>
    <connection from="e_38" to="e_40" fromLane="1" toLane="1" via=":n_i3_9_1" dir="s" state="M"/>
    <connection from="e_38" to="e_88" fromLane="1" toLane="1" via=":n_i3_11_0" dir="l" state="m"/>
    <connection from="e_39" to="e_37" fromLane="0" toLane="0" via=":n_s6_0_0" dir="s" state="M"/>
    <connection from="e_39" to="e_37" fromLane="1" toLane="1" via=":n_s6_0_1" dir="s" state="M"/>
    <connection from="e_4" to="e_3" fromLane="0" toLane="0" via=":n_b1_0_0" dir="s" state="M"/>
    <connection from="e_4" to="e_3" fromLane="1" toLane="1" via=":n_b1_0_1" dir="s" state="M"/>
    <connection from="e_4" to="e_18" fromLane="1" toLane="0" via=":n_b1_2_0" dir="l" state="m"/>
    <connection from="e_40" to="e_42" fromLane="0" toLane="0" via=":n_b3_2_0" dir="s" state="M"/>
    <connection from="e_40" to="e_42" fromLane="1" toLane="1" via=":n_b3_2_1" dir="s" state="M"/>
    <connection from="e_41" to="e_88" fromLane="0" toLane="0" via=":n_i3_0_0" dir="r" state="M"/>
    <connection from="e_41" to="e_39" fromLane="0" toLane="0" via=":n_i3_1_0" dir="s" state="M"/>
    <connection from="e_41" to="e_39" fromLane="1" toLane="1" via=":n_i3_1_1" dir="s" state="M"/>
    <connection from="e_41" to="e_50" fromLane="1" toLane="1" via=":n_i3_3_0" dir="l" state="m"/>
    <connection from="e_42" to="e_44" fromLane="0" toLane="0" via=":n_b4_2_0" dir="s" state="m"/>
    <connection from="e_42" to="e_44" fromLane="1" toLane="0" via=":n_b4_2_1" dir="s" state="M"/>
    <connection from="e_43" to="e_41" fromLane="0" toLane="0" via=":n_b3_0_0" dir="s" state="M"/>
    <connection from="e_43" to="e_41" fromLane="1" toLane="1" via=":n_b3_0_1" dir="s" state="M"/>
    <connection from="e_44" to="e_49" fromLane="0" toLane="0" via=":n_i4_6_0" dir="r" state="M"/>
    <connection from="e_44" to="e_46" fromLane="0" toLane="0" via=":n_i4_7_0" dir="s" state="M"/>
    <connection from="e_44" to="e_34" fromLane="0" toLane="0" via=":n_i4_8_0" dir="l" state="m"/>
    <connection from="e_45" to="e_43" fromLane="0" toLane="0" via=":n_b4_0_0" dir="s" state="M"/>
    <connection from="e_45" to="e_43" fromLane="0" toLane="1" via=":n_b4_0_1" dir="s" state="M"/>
    <connection from="e_46" to="e_48" fromLane="0" toLane="0" via=":n_i5_2_0" dir="r" state="m"/>
    <connection from="e_46" to="e_35" fromLane="0" toLane="0" via=":n_i5_3_0" dir="l" state="m"/>
    <connection from="e_47" to="e_34" fromLane="0" toLane="0" via=":n_i4_0_0" dir="r" state="M"/>
    <connection from="e_47" to="e_45" fromLane="0" toLane="0" via=":n_i4_1_0" dir="s" state="M"/>
    <connection from="e_47" to="e_49" fromLane="0" toLane="0" via=":n_i4_2_0" dir="l" state="m"/>
    <connection from="e_48" to="e_78" fromLane="0" toLane="0" via=":n_i9_4_0" dir="r" state="M"/>
    <connection from="e_48" to="e_81" fromLane="0" toLane="0" via=":n_i9_5_0" dir="s" state="M"/>
    <connection from="e_49" to="e_55" fromLane="0" toLane="0" via=":n_m5_4_0" dir="r" state="M"/>
    <connection from="e_49" to="e_58" fromLane="0" toLane="0" via=":n_m5_5_0" dir="s" state="M"/>
    <connection from="e_5" to="e_4" fromLane="0" toLane="0" via=":n_b2_0_0" dir="s" state="M"/>
    <connection from="e_5" to="e_4" fromLane="0" toLane="1" via=":n_b2_0_1" dir="s" state="M"/>
    <connection from="e_50" to="e_60" fromLane="0" toLane="0" via=":n_b5_2_0" dir="s" state="M"/>
    <connection from="e_50" to="e_60" fromLane="1" toLane="1" via=":n_b5_2_1" dir="s" state="M"/>
    <connection from="e_51" to="e_29_u" fromLane="0" toLane="0" via=":n_m4_2_0" dir="s" state="M"/>
    <connection from="e_51" to="e_29_u" fromLane="1" toLane="1" via=":n_m4_2_1" dir="s" state="M"/>
    <connection from="e_52" to="e_38" fromLane="0" toLane="0" via=":n_s6_2_0" dir="s" state="M"/>
    <connection from="e_52" to="e_38" fromLane="1" toLane="1" via=":n_s6_2_1" dir="s" state="M"/>
    <connection from="e_53" to="e_64" fromLane="0" toLane="0" via=":n_r7_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="e_53" to="e_64" fromLane="1" toLane="1" via=":n_r7_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="e_54" to="e_40" fromLane="0" toLane="0" via=":n_i3_4_0" dir="r" state="m"/>
    <connection from="e_54" to="e_88" fromLane="0" toLane="0" via=":n_i3_5_0" dir="s" state="m"/>
    <connection from="e_54" to="e_88" fromLane="1" toLane="1" via=":n_i3_5_1" dir="s" state="m"/>
    <connection from="e_54" to="e_39" fromLane="1" toLane="1" via=":n_i3_7_0" dir="l" state="m"/>
    <connection from="e_55" to="e_56" fromLane="0" toLane="0" via=":n_s8_0_0" dir="s" state="M"/>
    <connection from="e_56" to="e_89" fromLane="0" toLane="0" via=":n_s14_1_0" dir="s" state="M"/>
    <connection from="e_57" to="e_58" fromLane="0" toLane="0" via=":n_m5_2_0" dir="r" state="m"/>
    <connection from="e_57" to="e_59" fromLane="0" toLane="0" via=":n_m5_3_0" dir="l" state="m"/>
    <connection from="e_58" to="e_76" fromLane="0" toLane="0" via=":n_i8_4_0" dir="r" state="m"/>
    <connection from="e_58" to="e_77" fromLane="0" toLane="0" via=":n_i8_5_0" dir="l" state="m"/>
    <connection from="e_59" to="e_46" fromLane="0" toLane="0" via=":n_i4_3_0" dir="r" state="m"/>
    <connection from="e_59" to="e_34" fromLane="0" toLane="0" via=":n_i4_4_0" dir="s" state="m"/>
    <connection from="e_59" to="e_45" fromLane="0" toLane="0" via=":n_i4_5_0" dir="l" state="m"/>
    <connection from="e_6" to="e_5" fromLane="0" toLane="0" via=":n_i2_0_0" dir="s" state="M"/>
    <connection from="e_6" to="e_22" fromLane="0" toLane="0" via=":n_i2_1_0" dir="l" state="m"/>
    <connection from="e_60" to="e_69" fromLane="0" toLane="0" via=":n_b6_2_0" dir="s" state="m"/>
    <connection from="e_60" to="e_69" fromLane="1" toLane="0" via=":n_b6_2_1" dir="s" state="M"/>
    <connection from="e_61" to="e_54" fromLane="0" toLane="0" via=":n_b5_0_0" dir="s" state="M"/>
    <connection from="e_61" to="e_54" fromLane="1" toLane="1" via=":n_b5_0_1" dir="s" state="M"/>
    <connection from="e_62" to="e_57" fromLane="0" toLane="0" via=":n_s8_1_0" dir="s" state="M"/>
    <connection from="e_63" to="e_94" fromLane="0" toLane="0" via=":n_s7_r_0_0" dir="s" state="M"/>
    <connection from="e_63" to="e_94" fromLane="1" toLane="1" via=":n_s7_r_0_1" dir="s" state="M"/>
    <connection from="e_64" to="e_67" fromLane="0" toLane="0" via=":n_r8_0_0" dir="R" state="M"/>
    <connection from="e_64" to="e_65" fromLane="0" toLane="0" via=":n_r8_1_0" dir="s" state="M"/>
    <connection from="e_64" to="e_65" fromLane="1" toLane="1" via=":n_r8_1_1" dir="s" state="M"/>
    <connection from="e_65" to="e_66" fromLane="0" toLane="0" via=":n_r6_1_0" dir="s" state="M"/>
    <connection from="e_65" to="e_66" fromLane="1" toLane="1" via=":n_r6_1_1" dir="s" state="M"/>
    <connection from="e_66" to="e_63" fromLane="0" toLane="0" via=":n_r5_0_0" dir="R" state="M"/>
    <connection from="e_66" to="e_91" fromLane="0" toLane="0" via=":n_r5_1_0" dir="s" state="M"/>
    <connection from="e_66" to="e_91" fromLane="1" toLane="1" via=":n_r5_1_1" dir="s" state="M"/>
    <connection from="e_67" to="e_71" fromLane="0" toLane="0" via=":n_s9_1_0" dir="s" state="M"/>
    <connection from="e_68" to="e_66" fromLane="0" toLane="0" via=":n_r6_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="e_69" to="e_72" fromLane="0" toLane="0" via=":n_i6_4_0" dir="r" state="m"/>
    <connection from="e_69" to="e_73" fromLane="0" toLane="0" via=":n_i6_5_0" dir="l" state="m"/>
    <connection from="e_7" to="e_17" fromLane="0" toLane="0" via=":n_r2_0_0" dir="s" state="M"/>
    <connection from="e_7" to="e_8_b" fromLane="0" toLane="0" via=":n_r2_1_0" dir="s" state="M"/>
    <connection from="e_7" to="e_8_b" fromLane="1" toLane="1" via=":n_r2_1_1" dir="s" state="M"/>
    <connection from="e_70" to="e_61" fromLane="0" toLane="0" via=":n_b6_0_0" dir="s" state="M"/>
    <connection from="e_70" to="e_61" fromLane="0" toLane="1" via=":n_b6_0_1" dir="s" state="M"/>
    <connection from="e_71" to="e_73" fromLane="0" toLane="0" via=":n_i6_2_0" dir="s" state="M"/>
    <connection from="e_71" to="e_70" fromLane="0" toLane="0" via=":n_i6_3_0" dir="l" state="m"/>
    <connection from="e_72" to="e_68" fromLane="0" toLane="0" via=":n_s9_0_0" dir="s" state="M"/>
    <connection from="e_73" to="e_80" fromLane="0" toLane="0" via=":n_i7_6_0" dir="r" state="M"/>
    <connection from="e_73" to="e_75" fromLane="0" toLane="0" via=":n_i7_7_0" dir="s" state="M"/>
    <connection from="e_73" to="e_90" fromLane="0" toLane="0" via=":n_i7_8_0" dir="l" state="m"/>
    <connection from="e_74" to="e_70" fromLane="0" toLane="0" via=":n_i6_0_0" dir="r" state="M"/>
    <connection from="e_74" to="e_72" fromLane="0" toLane="0" via=":n_i6_1_0" dir="s" state="M"/>
    <connection from="e_75" to="e_77" fromLane="0" toLane="0" via=":n_i8_2_0" dir="s" state="M"/>
    <connection from="e_75" to="e_86" fromLane="0" toLane="0" via=":n_i8_3_0" dir="l" state="m"/>
    <connection from="e_76" to="e_90" fromLane="0" toLane="0" via=":n_i7_0_0" dir="r" state="M"/>
    <connection from="e_76" to="e_74" fromLane="0" toLane="0" via=":n_i7_1_0" dir="s" state="M"/>
    <connection from="e_76" to="e_80" fromLane="0" toLane="0" via=":n_i7_2_0" dir="l" state="m"/>
    <connection from="e_77" to="e_81" fromLane="0" toLane="0" via=":n_i9_2_0" dir="r" state="m"/>
    <connection from="e_77" to="e_79" fromLane="0" toLane="0" via=":n_i9_3_0" dir="l" state="m"/>
    <connection from="e_78" to="e_86" fromLane="0" toLane="0" via=":n_i8_0_0" dir="r" state="M"/>
    <connection from="e_78" to="e_76" fromLane="0" toLane="0" via=":n_i8_1_0" dir="s" state="M"/>
    <connection from="e_79" to="e_35" fromLane="0" toLane="0" via=":n_i5_0_0" dir="s" state="M"/>
    <connection from="e_79" to="e_47" fromLane="0" toLane="0" via=":n_i5_1_0" dir="l" state="m"/>
    <connection from="e_80" to="e_83" fromLane="0" toLane="0" via=":n_s10_1_0" dir="s" state="M"/>
    <connection from="e_81" to="e_84" fromLane="0" toLane="0" via=":n_s11_1_0" dir="s" state="M"/>
    <connection from="e_82" to="e_79" fromLane="0" toLane="0" via=":n_i9_0_0" dir="s" state="M"/>
    <connection from="e_82" to="e_78" fromLane="0" toLane="0" via=":n_i9_1_0" dir="l" state="m"/>
    <connection from="e_83" to="e_82" fromLane="0" toLane="0" via=":n_s11_0_0" dir="s" state="M"/>
    <connection from="e_84" to="e_85" fromLane="0" toLane="0" via=":n_s10_0_0" dir="s" state="M"/>
    <connection from="e_85" to="e_75" fromLane="0" toLane="0" via=":n_i7_3_0" dir="r" state="m"/>
    <connection from="e_85" to="e_90" fromLane="0" toLane="0" via=":n_i7_4_0" dir="s" state="m"/>
    <connection from="e_85" to="e_74" fromLane="0" toLane="0" via=":n_i7_5_0" dir="l" state="m"/>
    <connection from="e_86" to="e_59" fromLane="0" toLane="0" via=":n_m5_0_0" dir="s" state="M"/>
    <connection from="e_86" to="e_55" fromLane="0" toLane="0" via=":n_m5_1_0" dir="l" state="m"/>
    <connection from="e_87" to="e_39" fromLane="0" toLane="0" via=":n_i3_12_0" dir="r" state="m"/>
    <connection from="e_87" to="e_50" fromLane="0" toLane="0" via=":n_i3_13_0" dir="s" state="m"/>
    <connection from="e_87" to="e_50" fromLane="1" toLane="1" via=":n_i3_13_1" dir="s" state="m"/>
    <connection from="e_87" to="e_40" fromLane="1" toLane="1" via=":n_i3_15_0" dir="l" state="m"/>
    <connection from="e_88" to="e_26" fromLane="0" toLane="0" via=":n_m2_0_0" dir="s" state="M"/>
    <connection from="e_88" to="e_26" fromLane="1" toLane="1" via=":n_m2_0_1" dir="s" state="M"/>
    <connection from="e_88" to="e_30" fromLane="1" toLane="0" via=":n_m2_2_0" dir="l" state="m"/>
    <connection from="e_89" to="e_74" fromLane="0" toLane="0" via=":n_i7_9_0" dir="r" state="m"/>
    <connection from="e_89" to="e_80" fromLane="0" toLane="0" via=":n_i7_10_0" dir="s" state="m"/>
    <connection from="e_89" to="e_75" fromLane="0" toLane="0" via=":n_i7_11_0" dir="l" state="m"/>
    <connection from="e_8_b" to="e_8_u" fromLane="0" toLane="0" via=":n_r4_tmp_2_0" dir="s" state="M"/>
    <connection from="e_8_b" to="e_8_u" fromLane="1" toLane="1" via=":n_r4_tmp_2_1" dir="s" state="M"/>
    <connection from="e_8_u" to="e_9" fromLane="0" toLane="0" via=":n_r4_0_0" dir="s" state="M"/>
    <connection from="e_8_u" to="e_9" fromLane="1" toLane="1" via=":n_r4_0_1" dir="s" state="M"/>
    <connection from="e_9" to="e_10" fromLane="0" toLane="0" via=":n_r3_0_0" dir="R" state="M"/>
    <connection from="e_9" to="e_92" fromLane="0" toLane="0" via=":n_r3_1_0" dir="s" state="M"/>
    <connection from="e_9" to="e_92" fromLane="1" toLane="1" via=":n_r3_1_1" dir="s" state="M"/>
    <connection from="e_90" to="e_62" fromLane="0" toLane="0" via=":n_s14_0_0" dir="s" state="M"/>
    <connection from="e_91" to="e_64" fromLane="0" toLane="0" via=":n_r7_2_0" dir="s" state="M"/>
    <connection from="e_91" to="e_64" fromLane="1" toLane="1" via=":n_r7_2_1" dir="s" state="M"/>
    <connection from="e_92" to="e_7" fromLane="0" toLane="0" via=":n_r1_2_0" dir="s" state="M"/>
    <connection from="e_92" to="e_7" fromLane="1" toLane="1" via=":n_r1_2_1" dir="s" state="M"/>
    <connection from="e_93" to="e_53" fromLane="0" toLane="0" via=":n_s7_r_2_0" dir="s" state="M"/>
    <connection from="e_93" to="e_53" fromLane="1" toLane="1" via=":n_s7_r_2_1" dir="s" state="M"/>
    <connection from="e_94" to="e_52" fromLane="0" toLane="0" via=":n_s7_l_0_0" dir="s" state="M"/>
    <connection from="e_94" to="e_51" fromLane="0" toLane="0" via=":n_s7_l_1_0" dir="s" state="M"/>
    <connection from="e_94" to="e_51" fromLane="1" toLane="1" via=":n_s7_l_1_1" dir="s" state="M"/>

    <connection from=":n_b1_0" to="e_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b1_0" to="e_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b1_2" to="e_18" fromLane="0" toLane="0" via=":n_b1_6_0" dir="l" state="m"/>
    <connection from=":n_b1_6" to="e_18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_b1_3" to="e_18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b1_4" to="e_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b1_4" to="e_13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b2_0" to="e_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b2_0" to="e_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b2_2" to="e_14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b2_2" to="e_14" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":n_b3_0" to="e_41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b3_0" to="e_41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b3_2" to="e_42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b3_2" to="e_42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b4_0" to="e_43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b4_0" to="e_43" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b4_2" to="e_44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b4_2" to="e_44" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":n_b5_0" to="e_54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b5_0" to="e_54" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b5_2" to="e_60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b5_2" to="e_60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b6_0" to="e_61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b6_0" to="e_61" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_b6_2" to="e_69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_b6_2" to="e_69" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":n_i1_0" to="e_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i1_0" to="e_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i1_2" to="e_25" fromLane="0" toLane="1" via=":n_i1_8_0" dir="l" state="m"/>
    <connection from=":n_i1_8" to="e_25" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i1_3" to="e_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i1_4" to="e_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i1_5" to="e_25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i1_6" to="e_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i1_6" to="e_12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i2_0" to="e_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i2_1" to="e_22" fromLane="0" toLane="0" via=":n_i2_6_0" dir="l" state="m"/>
    <connection from=":n_i2_6" to="e_22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i2_2" to="e_15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i2_3" to="e_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i2_4" to="e_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i2_5" to="e_15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i3_0" to="e_88" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i3_1" to="e_39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i3_1" to="e_39" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i3_3" to="e_50" fromLane="0" toLane="1" via=":n_i3_16_0" dir="l" state="m"/>
    <connection from=":n_i3_16" to="e_50" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i3_4" to="e_40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i3_5" to="e_88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i3_5" to="e_88" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i3_7" to="e_39" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i3_8" to="e_50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i3_9" to="e_40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i3_9" to="e_40" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i3_11" to="e_88" fromLane="0" toLane="1" via=":n_i3_17_0" dir="l" state="m"/>
    <connection from=":n_i3_17" to="e_88" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i3_12" to="e_39" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i3_13" to="e_50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i3_13" to="e_50" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_i3_15" to="e_40" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_i4_0" to="e_34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i4_1" to="e_45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i4_2" to="e_49" fromLane="0" toLane="0" via=":n_i4_12_0" dir="l" state="m"/>
    <connection from=":n_i4_12" to="e_49" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i4_3" to="e_46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i4_4" to="e_34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i4_5" to="e_45" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i4_6" to="e_49" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i4_7" to="e_46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i4_8" to="e_34" fromLane="0" toLane="0" via=":n_i4_13_0" dir="l" state="m"/>
    <connection from=":n_i4_13" to="e_34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i4_9" to="e_45" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i4_10" to="e_49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i4_11" to="e_46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i5_0" to="e_35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i5_1" to="e_47" fromLane="0" toLane="0" via=":n_i5_6_0" dir="l" state="m"/>
    <connection from=":n_i5_6" to="e_47" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i5_2" to="e_48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i5_3" to="e_35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i5_4" to="e_47" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i5_5" to="e_48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i6_0" to="e_70" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i6_1" to="e_72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i6_2" to="e_73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i6_3" to="e_70" fromLane="0" toLane="0" via=":n_i6_6_0" dir="l" state="m"/>
    <connection from=":n_i6_6" to="e_70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i6_4" to="e_72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i6_5" to="e_73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i7_0" to="e_90" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i7_1" to="e_74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i7_2" to="e_80" fromLane="0" toLane="0" via=":n_i7_12_0" dir="l" state="m"/>
    <connection from=":n_i7_12" to="e_80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i7_3" to="e_75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i7_4" to="e_90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i7_5" to="e_74" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i7_6" to="e_80" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i7_7" to="e_75" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i7_8" to="e_90" fromLane="0" toLane="0" via=":n_i7_13_0" dir="l" state="m"/>
    <connection from=":n_i7_13" to="e_90" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i7_9" to="e_74" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i7_10" to="e_80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i7_11" to="e_75" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i8_0" to="e_86" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i8_1" to="e_76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i8_2" to="e_77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i8_3" to="e_86" fromLane="0" toLane="0" via=":n_i8_6_0" dir="l" state="m"/>
    <connection from=":n_i8_6" to="e_86" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i8_4" to="e_76" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i8_5" to="e_77" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i9_0" to="e_79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_i9_1" to="e_78" fromLane="0" toLane="0" via=":n_i9_6_0" dir="l" state="m"/>
    <connection from=":n_i9_6" to="e_78" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i9_2" to="e_81" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i9_3" to="e_79" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_i9_4" to="e_78" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_i9_5" to="e_81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m1_b_0" to="e_28_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m1_b_0" to="e_28_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m1_u_0" to="e_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m1_u_1" to="e_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m1_u_1" to="e_21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m2_0" to="e_26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m2_0" to="e_26" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m2_2" to="e_30" fromLane="0" toLane="0" via=":n_m2_6_0" dir="l" state="m"/>
    <connection from=":n_m2_6" to="e_30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_m2_3" to="e_30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m2_4" to="e_87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m2_4" to="e_87" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m3_0" to="e_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m3_1" to="e_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m3_2" to="e_23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_m3_3" to="e_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m4_0" to="e_29_u" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m4_0" to="e_29_u" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m4_2" to="e_29_u" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m4_2" to="e_29_u" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m4_4" to="e_36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m4_4" to="e_36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_m5_0" to="e_59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_m5_1" to="e_55" fromLane="0" toLane="0" via=":n_m5_6_0" dir="l" state="m"/>
    <connection from=":n_m5_6" to="e_55" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_m5_2" to="e_58" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_m5_3" to="e_59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n_m5_4" to="e_55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_m5_5" to="e_58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r1_0" to="e_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r1_0" to="e_7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r1_2" to="e_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r1_2" to="e_7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r2_0" to="e_17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r2_1" to="e_8_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r2_1" to="e_8_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r3_0" to="e_10" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n_r3_1" to="e_92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r3_1" to="e_92" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r4_0" to="e_9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r4_0" to="e_9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r4_tmp_0" to="e_8_u" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n_r4_tmp_0" to="e_8_u" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n_r4_tmp_2" to="e_8_u" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r4_tmp_2" to="e_8_u" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r5_0" to="e_63" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n_r5_1" to="e_91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r5_1" to="e_91" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r6_0" to="e_66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r6_1" to="e_66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r6_1" to="e_66" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r7_0" to="e_64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r7_0" to="e_64" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r7_2" to="e_64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r7_2" to="e_64" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_r8_0" to="e_67" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n_r8_1" to="e_65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_r8_1" to="e_65" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s1_0" to="e_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s1_0" to="e_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s1_2" to="e_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s1_2" to="e_11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s10_0" to="e_85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s10_1" to="e_83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s11_0" to="e_82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s11_1" to="e_84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s12_0" to="e_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s12_1" to="e_16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s13_0" to="e_27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s13_1" to="e_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s14_0" to="e_62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s14_1" to="e_89" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s2_0" to="e_19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s3_0" to="e_24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s4_0" to="e_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s5_0" to="e_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s6_0" to="e_37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s6_0" to="e_37" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s6_2" to="e_38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s6_2" to="e_38" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s7_l_0" to="e_52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s7_l_1" to="e_51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s7_l_1" to="e_51" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s7_l_3" to="e_93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s7_l_3" to="e_93" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s7_r_0" to="e_94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s7_r_0" to="e_94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s7_r_2" to="e_53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s7_r_2" to="e_53" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n_s8_0" to="e_56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s8_1" to="e_57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s9_0" to="e_68" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_s9_1" to="e_71" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="n_r5 n_r6 n_r7 n_r8" edges="e_64 e_65 e_66 e_91"/>
    <roundabout nodes="n_r1 n_r2 n_r3 n_r4 n_r4_tmp" edges="e_7 e_8_b e_8_u e_9 e_92"/>

</net>
