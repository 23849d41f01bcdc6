<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-11T23:57:35.432155+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="200"/>
        <grid.attach-length value="200"/>
    </grid_network>

    <output>
        <output-file value="/work/main/sumo_nets/grid.net.xml"/>
    </output>

    <processing>
        <turn-lanes value="1"/>
        <turn-lanes.length value="40"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <random_number>
        <seed value="42"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1200.00,1200.00" origBoundary="0.00,0.00,1200.00,1200.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="193.60,212.00 193.25,209.55 192.20,207.80 190.45,206.75 188.00,206.40"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="24.00" shape="193.60,212.00 193.60,188.00"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="24.00" shape="196.80,212.00 196.80,188.00"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.84" length="6.30" shape="200.00,212.00 200.71,205.74"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="3.65" length="1.44" shape="200.00,212.00 200.80,210.80"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" speed="9.84" length="15.70" shape="200.71,205.74 200.75,205.35 203.00,200.60 206.75,197.75 212.00,196.80"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="3.65" length="3.23" shape="200.80,210.80 201.60,210.40 202.40,210.80 203.20,212.00"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="6.51" length="9.03" shape="212.00,206.40 209.55,206.75 207.80,207.80 206.75,209.55 206.40,212.00"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="13.89" length="24.00" shape="212.00,206.40 188.00,206.40"/>
        <lane id=":A0_6_1" index="1" speed="13.89" length="24.00" shape="212.00,203.20 188.00,203.20"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="9.84" length="6.30" shape="212.00,200.00 205.74,199.29"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="3.65" length="1.44" shape="212.00,200.00 210.80,199.20"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="9.84" length="15.70" shape="205.74,199.29 205.35,199.25 200.60,197.00 197.75,193.25 196.80,188.00"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="3.65" length="3.23" shape="210.80,199.20 210.40,198.40 210.80,197.60 212.00,196.80"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="6.51" length="9.03" shape="206.40,188.00 206.75,190.45 207.80,192.20 209.55,193.25 212.00,193.60"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="13.89" length="24.00" shape="206.40,188.00 206.40,212.00"/>
        <lane id=":A0_11_1" index="1" speed="13.89" length="24.00" shape="203.20,188.00 203.20,212.00"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="9.84" length="6.30" shape="200.00,188.00 199.29,194.26"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="3.65" length="1.44" shape="200.00,188.00 199.20,189.20"/>
    </edge>
    <edge id=":A0_24" function="internal">
        <lane id=":A0_24_0" index="0" speed="9.84" length="15.70" shape="199.29,194.26 199.25,194.65 197.00,199.40 193.25,202.25 188.00,203.20"/>
    </edge>
    <edge id=":A0_25" function="internal">
        <lane id=":A0_25_0" index="0" speed="3.65" length="3.23" shape="199.20,189.20 198.40,189.60 197.60,189.20 196.80,188.00"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="6.51" length="9.03" shape="188.00,193.60 190.45,193.25 192.20,192.20 193.25,190.45 193.60,188.00"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="13.89" length="24.00" shape="188.00,193.60 212.00,193.60"/>
        <lane id=":A0_16_1" index="1" speed="13.89" length="24.00" shape="188.00,196.80 212.00,196.80"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="9.84" length="6.30" shape="188.00,200.00 194.26,200.71"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="3.65" length="1.44" shape="188.00,200.00 189.20,200.80"/>
    </edge>
    <edge id=":A0_26" function="internal">
        <lane id=":A0_26_0" index="0" speed="9.84" length="15.70" shape="194.26,200.71 194.65,200.75 199.40,203.00 202.25,206.75 203.20,212.00"/>
    </edge>
    <edge id=":A0_27" function="internal">
        <lane id=":A0_27_0" index="0" speed="3.65" length="3.23" shape="189.20,200.80 189.60,201.60 189.20,202.40 188.00,203.20"/>
    </edge>
    <edge id=":A0A1.160.00_0" function="internal">
        <lane id=":A0A1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,356.00 206.40,364.00"/>
        <lane id=":A0A1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,356.00 203.20,364.00"/>
        <lane id=":A0A1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,356.00 202.70,358.46 201.60,360.00 200.50,361.54 200.00,364.00"/>
    </edge>
    <edge id=":A0B0.160.00_0" function="internal">
        <lane id=":A0B0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="356.00,193.60 364.00,193.60"/>
        <lane id=":A0B0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="356.00,196.80 364.00,196.80"/>
        <lane id=":A0B0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="356.00,196.80 358.46,197.30 360.00,198.40 361.54,199.50 364.00,200.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="193.60,412.00 193.25,409.55 192.20,407.80 190.45,406.75 188.00,406.40"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="24.00" shape="193.60,412.00 193.60,388.00"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="24.00" shape="196.80,412.00 196.80,388.00"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.84" length="6.30" shape="200.00,412.00 200.71,405.74"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="3.65" length="1.44" shape="200.00,412.00 200.80,410.80"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="9.84" length="15.70" shape="200.71,405.74 200.75,405.35 203.00,400.60 206.75,397.75 212.00,396.80"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="3.65" length="3.23" shape="200.80,410.80 201.60,410.40 202.40,410.80 203.20,412.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.51" length="9.03" shape="212.00,406.40 209.55,406.75 207.80,407.80 206.75,409.55 206.40,412.00"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="24.00" shape="212.00,406.40 188.00,406.40"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="24.00" shape="212.00,403.20 188.00,403.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.84" length="6.30" shape="212.00,400.00 205.74,399.29"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="3.65" length="1.44" shape="212.00,400.00 210.80,399.20"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="9.84" length="15.70" shape="205.74,399.29 205.35,399.25 200.60,397.00 197.75,393.25 196.80,388.00"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="3.65" length="3.23" shape="210.80,399.20 210.40,398.40 210.80,397.60 212.00,396.80"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="6.51" length="9.03" shape="206.40,388.00 206.75,390.45 207.80,392.20 209.55,393.25 212.00,393.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="13.89" length="24.00" shape="206.40,388.00 206.40,412.00"/>
        <lane id=":A1_11_1" index="1" speed="13.89" length="24.00" shape="203.20,388.00 203.20,412.00"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="9.84" length="6.30" shape="200.00,388.00 199.29,394.26"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="3.65" length="1.44" shape="200.00,388.00 199.20,389.20"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="9.84" length="15.70" shape="199.29,394.26 199.25,394.65 197.00,399.40 193.25,402.25 188.00,403.20"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="3.65" length="3.23" shape="199.20,389.20 198.40,389.60 197.60,389.20 196.80,388.00"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="6.51" length="9.03" shape="188.00,393.60 190.45,393.25 192.20,392.20 193.25,390.45 193.60,388.00"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="13.89" length="24.00" shape="188.00,393.60 212.00,393.60"/>
        <lane id=":A1_16_1" index="1" speed="13.89" length="24.00" shape="188.00,396.80 212.00,396.80"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.84" length="6.30" shape="188.00,400.00 194.26,400.71"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="3.65" length="1.44" shape="188.00,400.00 189.20,400.80"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="9.84" length="15.70" shape="194.26,400.71 194.65,400.75 199.40,403.00 202.25,406.75 203.20,412.00"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="3.65" length="3.23" shape="189.20,400.80 189.60,401.60 189.20,402.40 188.00,403.20"/>
    </edge>
    <edge id=":A1A0.160.00_0" function="internal">
        <lane id=":A1A0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,244.00 193.60,236.00"/>
        <lane id=":A1A0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,244.00 196.80,236.00"/>
        <lane id=":A1A0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,244.00 197.30,241.54 198.40,240.00 199.50,238.46 200.00,236.00"/>
    </edge>
    <edge id=":A1A2.160.00_0" function="internal">
        <lane id=":A1A2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,556.00 206.40,564.00"/>
        <lane id=":A1A2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,556.00 203.20,564.00"/>
        <lane id=":A1A2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,556.00 202.70,558.46 201.60,560.00 200.50,561.54 200.00,564.00"/>
    </edge>
    <edge id=":A1B1.160.00_0" function="internal">
        <lane id=":A1B1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="356.00,393.60 364.00,393.60"/>
        <lane id=":A1B1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="356.00,396.80 364.00,396.80"/>
        <lane id=":A1B1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="356.00,396.80 358.46,397.30 360.00,398.40 361.54,399.50 364.00,400.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="193.60,612.00 193.25,609.55 192.20,607.80 190.45,606.75 188.00,606.40"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="24.00" shape="193.60,612.00 193.60,588.00"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="24.00" shape="196.80,612.00 196.80,588.00"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.84" length="6.30" shape="200.00,612.00 200.71,605.74"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="3.65" length="1.44" shape="200.00,612.00 200.80,610.80"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" speed="9.84" length="15.70" shape="200.71,605.74 200.75,605.35 203.00,600.60 206.75,597.75 212.00,596.80"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" speed="3.65" length="3.23" shape="200.80,610.80 201.60,610.40 202.40,610.80 203.20,612.00"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="6.51" length="9.03" shape="212.00,606.40 209.55,606.75 207.80,607.80 206.75,609.55 206.40,612.00"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="13.89" length="24.00" shape="212.00,606.40 188.00,606.40"/>
        <lane id=":A2_6_1" index="1" speed="13.89" length="24.00" shape="212.00,603.20 188.00,603.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.84" length="6.30" shape="212.00,600.00 205.74,599.29"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="3.65" length="1.44" shape="212.00,600.00 210.80,599.20"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" speed="9.84" length="15.70" shape="205.74,599.29 205.35,599.25 200.60,597.00 197.75,593.25 196.80,588.00"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" speed="3.65" length="3.23" shape="210.80,599.20 210.40,598.40 210.80,597.60 212.00,596.80"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="6.51" length="9.03" shape="206.40,588.00 206.75,590.45 207.80,592.20 209.55,593.25 212.00,593.60"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="13.89" length="24.00" shape="206.40,588.00 206.40,612.00"/>
        <lane id=":A2_11_1" index="1" speed="13.89" length="24.00" shape="203.20,588.00 203.20,612.00"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="9.84" length="6.30" shape="200.00,588.00 199.29,594.26"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="3.65" length="1.44" shape="200.00,588.00 199.20,589.20"/>
    </edge>
    <edge id=":A2_24" function="internal">
        <lane id=":A2_24_0" index="0" speed="9.84" length="15.70" shape="199.29,594.26 199.25,594.65 197.00,599.40 193.25,602.25 188.00,603.20"/>
    </edge>
    <edge id=":A2_25" function="internal">
        <lane id=":A2_25_0" index="0" speed="3.65" length="3.23" shape="199.20,589.20 198.40,589.60 197.60,589.20 196.80,588.00"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="6.51" length="9.03" shape="188.00,593.60 190.45,593.25 192.20,592.20 193.25,590.45 193.60,588.00"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="13.89" length="24.00" shape="188.00,593.60 212.00,593.60"/>
        <lane id=":A2_16_1" index="1" speed="13.89" length="24.00" shape="188.00,596.80 212.00,596.80"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.84" length="6.30" shape="188.00,600.00 194.26,600.71"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="3.65" length="1.44" shape="188.00,600.00 189.20,600.80"/>
    </edge>
    <edge id=":A2_26" function="internal">
        <lane id=":A2_26_0" index="0" speed="9.84" length="15.70" shape="194.26,600.71 194.65,600.75 199.40,603.00 202.25,606.75 203.20,612.00"/>
    </edge>
    <edge id=":A2_27" function="internal">
        <lane id=":A2_27_0" index="0" speed="3.65" length="3.23" shape="189.20,600.80 189.60,601.60 189.20,602.40 188.00,603.20"/>
    </edge>
    <edge id=":A2A1.160.00_0" function="internal">
        <lane id=":A2A1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,444.00 193.60,436.00"/>
        <lane id=":A2A1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,444.00 196.80,436.00"/>
        <lane id=":A2A1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,444.00 197.30,441.54 198.40,440.00 199.50,438.46 200.00,436.00"/>
    </edge>
    <edge id=":A2A3.160.00_0" function="internal">
        <lane id=":A2A3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,756.00 206.40,764.00"/>
        <lane id=":A2A3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,756.00 203.20,764.00"/>
        <lane id=":A2A3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,756.00 202.70,758.46 201.60,760.00 200.50,761.54 200.00,764.00"/>
    </edge>
    <edge id=":A2B2.160.00_0" function="internal">
        <lane id=":A2B2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="356.00,593.60 364.00,593.60"/>
        <lane id=":A2B2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="356.00,596.80 364.00,596.80"/>
        <lane id=":A2B2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="356.00,596.80 358.46,597.30 360.00,598.40 361.54,599.50 364.00,600.00"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="193.60,812.00 193.25,809.55 192.20,807.80 190.45,806.75 188.00,806.40"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="24.00" shape="193.60,812.00 193.60,788.00"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="24.00" shape="196.80,812.00 196.80,788.00"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.84" length="6.30" shape="200.00,812.00 200.71,805.74"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="3.65" length="1.44" shape="200.00,812.00 200.80,810.80"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" speed="9.84" length="15.70" shape="200.71,805.74 200.75,805.35 203.00,800.60 206.75,797.75 212.00,796.80"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" speed="3.65" length="3.23" shape="200.80,810.80 201.60,810.40 202.40,810.80 203.20,812.00"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="6.51" length="9.03" shape="212.00,806.40 209.55,806.75 207.80,807.80 206.75,809.55 206.40,812.00"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="13.89" length="24.00" shape="212.00,806.40 188.00,806.40"/>
        <lane id=":A3_6_1" index="1" speed="13.89" length="24.00" shape="212.00,803.20 188.00,803.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="9.84" length="6.30" shape="212.00,800.00 205.74,799.29"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="3.65" length="1.44" shape="212.00,800.00 210.80,799.20"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" speed="9.84" length="15.70" shape="205.74,799.29 205.35,799.25 200.60,797.00 197.75,793.25 196.80,788.00"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" speed="3.65" length="3.23" shape="210.80,799.20 210.40,798.40 210.80,797.60 212.00,796.80"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="6.51" length="9.03" shape="206.40,788.00 206.75,790.45 207.80,792.20 209.55,793.25 212.00,793.60"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="13.89" length="24.00" shape="206.40,788.00 206.40,812.00"/>
        <lane id=":A3_11_1" index="1" speed="13.89" length="24.00" shape="203.20,788.00 203.20,812.00"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="9.84" length="6.30" shape="200.00,788.00 199.29,794.26"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="3.65" length="1.44" shape="200.00,788.00 199.20,789.20"/>
    </edge>
    <edge id=":A3_24" function="internal">
        <lane id=":A3_24_0" index="0" speed="9.84" length="15.70" shape="199.29,794.26 199.25,794.65 197.00,799.40 193.25,802.25 188.00,803.20"/>
    </edge>
    <edge id=":A3_25" function="internal">
        <lane id=":A3_25_0" index="0" speed="3.65" length="3.23" shape="199.20,789.20 198.40,789.60 197.60,789.20 196.80,788.00"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="6.51" length="9.03" shape="188.00,793.60 190.45,793.25 192.20,792.20 193.25,790.45 193.60,788.00"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="13.89" length="24.00" shape="188.00,793.60 212.00,793.60"/>
        <lane id=":A3_16_1" index="1" speed="13.89" length="24.00" shape="188.00,796.80 212.00,796.80"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="9.84" length="6.30" shape="188.00,800.00 194.26,800.71"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="3.65" length="1.44" shape="188.00,800.00 189.20,800.80"/>
    </edge>
    <edge id=":A3_26" function="internal">
        <lane id=":A3_26_0" index="0" speed="9.84" length="15.70" shape="194.26,800.71 194.65,800.75 199.40,803.00 202.25,806.75 203.20,812.00"/>
    </edge>
    <edge id=":A3_27" function="internal">
        <lane id=":A3_27_0" index="0" speed="3.65" length="3.23" shape="189.20,800.80 189.60,801.60 189.20,802.40 188.00,803.20"/>
    </edge>
    <edge id=":A3A2.160.00_0" function="internal">
        <lane id=":A3A2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,644.00 193.60,636.00"/>
        <lane id=":A3A2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,644.00 196.80,636.00"/>
        <lane id=":A3A2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,644.00 197.30,641.54 198.40,640.00 199.50,638.46 200.00,636.00"/>
    </edge>
    <edge id=":A3A4.160.00_0" function="internal">
        <lane id=":A3A4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,956.00 206.40,964.00"/>
        <lane id=":A3A4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,956.00 203.20,964.00"/>
        <lane id=":A3A4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,956.00 202.70,958.46 201.60,960.00 200.50,961.54 200.00,964.00"/>
    </edge>
    <edge id=":A3B3.160.00_0" function="internal">
        <lane id=":A3B3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="356.00,793.60 364.00,793.60"/>
        <lane id=":A3B3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="356.00,796.80 364.00,796.80"/>
        <lane id=":A3B3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="356.00,796.80 358.46,797.30 360.00,798.40 361.54,799.50 364.00,800.00"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" shape="193.60,1012.00 193.25,1009.55 192.20,1007.80 190.45,1006.75 188.00,1006.40"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="24.00" shape="193.60,1012.00 193.60,988.00"/>
        <lane id=":A4_1_1" index="1" speed="13.89" length="24.00" shape="196.80,1012.00 196.80,988.00"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="9.84" length="6.30" shape="200.00,1012.00 200.71,1005.74"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="3.65" length="1.44" shape="200.00,1012.00 200.80,1010.80"/>
    </edge>
    <edge id=":A4_20" function="internal">
        <lane id=":A4_20_0" index="0" speed="9.84" length="15.70" shape="200.71,1005.74 200.75,1005.35 203.00,1000.60 206.75,997.75 212.00,996.80"/>
    </edge>
    <edge id=":A4_21" function="internal">
        <lane id=":A4_21_0" index="0" speed="3.65" length="3.23" shape="200.80,1010.80 201.60,1010.40 202.40,1010.80 203.20,1012.00"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="6.51" length="9.03" shape="212.00,1006.40 209.55,1006.75 207.80,1007.80 206.75,1009.55 206.40,1012.00"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="13.89" length="24.00" shape="212.00,1006.40 188.00,1006.40"/>
        <lane id=":A4_6_1" index="1" speed="13.89" length="24.00" shape="212.00,1003.20 188.00,1003.20"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="9.84" length="6.30" shape="212.00,1000.00 205.74,999.29"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="3.65" length="1.44" shape="212.00,1000.00 210.80,999.20"/>
    </edge>
    <edge id=":A4_22" function="internal">
        <lane id=":A4_22_0" index="0" speed="9.84" length="15.70" shape="205.74,999.29 205.35,999.25 200.60,997.00 197.75,993.25 196.80,988.00"/>
    </edge>
    <edge id=":A4_23" function="internal">
        <lane id=":A4_23_0" index="0" speed="3.65" length="3.23" shape="210.80,999.20 210.40,998.40 210.80,997.60 212.00,996.80"/>
    </edge>
    <edge id=":A4_10" function="internal">
        <lane id=":A4_10_0" index="0" speed="6.51" length="9.03" shape="206.40,988.00 206.75,990.45 207.80,992.20 209.55,993.25 212.00,993.60"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="13.89" length="24.00" shape="206.40,988.00 206.40,1012.00"/>
        <lane id=":A4_11_1" index="1" speed="13.89" length="24.00" shape="203.20,988.00 203.20,1012.00"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="9.84" length="6.30" shape="200.00,988.00 199.29,994.26"/>
    </edge>
    <edge id=":A4_14" function="internal">
        <lane id=":A4_14_0" index="0" speed="3.65" length="1.44" shape="200.00,988.00 199.20,989.20"/>
    </edge>
    <edge id=":A4_24" function="internal">
        <lane id=":A4_24_0" index="0" speed="9.84" length="15.70" shape="199.29,994.26 199.25,994.65 197.00,999.40 193.25,1002.25 188.00,1003.20"/>
    </edge>
    <edge id=":A4_25" function="internal">
        <lane id=":A4_25_0" index="0" speed="3.65" length="3.23" shape="199.20,989.20 198.40,989.60 197.60,989.20 196.80,988.00"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="6.51" length="9.03" shape="188.00,993.60 190.45,993.25 192.20,992.20 193.25,990.45 193.60,988.00"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" speed="13.89" length="24.00" shape="188.00,993.60 212.00,993.60"/>
        <lane id=":A4_16_1" index="1" speed="13.89" length="24.00" shape="188.00,996.80 212.00,996.80"/>
    </edge>
    <edge id=":A4_18" function="internal">
        <lane id=":A4_18_0" index="0" speed="9.84" length="6.30" shape="188.00,1000.00 194.26,1000.71"/>
    </edge>
    <edge id=":A4_19" function="internal">
        <lane id=":A4_19_0" index="0" speed="3.65" length="1.44" shape="188.00,1000.00 189.20,1000.80"/>
    </edge>
    <edge id=":A4_26" function="internal">
        <lane id=":A4_26_0" index="0" speed="9.84" length="15.70" shape="194.26,1000.71 194.65,1000.75 199.40,1003.00 202.25,1006.75 203.20,1012.00"/>
    </edge>
    <edge id=":A4_27" function="internal">
        <lane id=":A4_27_0" index="0" speed="3.65" length="3.23" shape="189.20,1000.80 189.60,1001.60 189.20,1002.40 188.00,1003.20"/>
    </edge>
    <edge id=":A4A3.160.00_0" function="internal">
        <lane id=":A4A3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,844.00 193.60,836.00"/>
        <lane id=":A4A3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,844.00 196.80,836.00"/>
        <lane id=":A4A3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,844.00 197.30,841.54 198.40,840.00 199.50,838.46 200.00,836.00"/>
    </edge>
    <edge id=":A4B4.160.00_0" function="internal">
        <lane id=":A4B4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="356.00,993.60 364.00,993.60"/>
        <lane id=":A4B4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="356.00,996.80 364.00,996.80"/>
        <lane id=":A4B4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="356.00,996.80 358.46,997.30 360.00,998.40 361.54,999.50 364.00,1000.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="393.60,212.00 393.25,209.55 392.20,207.80 390.45,206.75 388.00,206.40"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="24.00" shape="393.60,212.00 393.60,188.00"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="24.00" shape="396.80,212.00 396.80,188.00"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.84" length="6.30" shape="400.00,212.00 400.71,205.74"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="3.65" length="1.44" shape="400.00,212.00 400.80,210.80"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" speed="9.84" length="15.70" shape="400.71,205.74 400.75,205.35 403.00,200.60 406.75,197.75 412.00,196.80"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" speed="3.65" length="3.23" shape="400.80,210.80 401.60,210.40 402.40,210.80 403.20,212.00"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="6.51" length="9.03" shape="412.00,206.40 409.55,206.75 407.80,207.80 406.75,209.55 406.40,212.00"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="24.00" shape="412.00,206.40 388.00,206.40"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="24.00" shape="412.00,203.20 388.00,203.20"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.84" length="6.30" shape="412.00,200.00 405.74,199.29"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="3.65" length="1.44" shape="412.00,200.00 410.80,199.20"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" speed="9.84" length="15.70" shape="405.74,199.29 405.35,199.25 400.60,197.00 397.75,193.25 396.80,188.00"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" speed="3.65" length="3.23" shape="410.80,199.20 410.40,198.40 410.80,197.60 412.00,196.80"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="6.51" length="9.03" shape="406.40,188.00 406.75,190.45 407.80,192.20 409.55,193.25 412.00,193.60"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="13.89" length="24.00" shape="406.40,188.00 406.40,212.00"/>
        <lane id=":B0_11_1" index="1" speed="13.89" length="24.00" shape="403.20,188.00 403.20,212.00"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="9.84" length="6.30" shape="400.00,188.00 399.29,194.26"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="3.65" length="1.44" shape="400.00,188.00 399.20,189.20"/>
    </edge>
    <edge id=":B0_24" function="internal">
        <lane id=":B0_24_0" index="0" speed="9.84" length="15.70" shape="399.29,194.26 399.25,194.65 397.00,199.40 393.25,202.25 388.00,203.20"/>
    </edge>
    <edge id=":B0_25" function="internal">
        <lane id=":B0_25_0" index="0" speed="3.65" length="3.23" shape="399.20,189.20 398.40,189.60 397.60,189.20 396.80,188.00"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="6.51" length="9.03" shape="388.00,193.60 390.45,193.25 392.20,192.20 393.25,190.45 393.60,188.00"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="13.89" length="24.00" shape="388.00,193.60 412.00,193.60"/>
        <lane id=":B0_16_1" index="1" speed="13.89" length="24.00" shape="388.00,196.80 412.00,196.80"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="9.84" length="6.30" shape="388.00,200.00 394.26,200.71"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="3.65" length="1.44" shape="388.00,200.00 389.20,200.80"/>
    </edge>
    <edge id=":B0_26" function="internal">
        <lane id=":B0_26_0" index="0" speed="9.84" length="15.70" shape="394.26,200.71 394.65,200.75 399.40,203.00 402.25,206.75 403.20,212.00"/>
    </edge>
    <edge id=":B0_27" function="internal">
        <lane id=":B0_27_0" index="0" speed="3.65" length="3.23" shape="389.20,200.80 389.60,201.60 389.20,202.40 388.00,203.20"/>
    </edge>
    <edge id=":B0A0.160.00_0" function="internal">
        <lane id=":B0A0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="244.00,206.40 236.00,206.40"/>
        <lane id=":B0A0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="244.00,203.20 236.00,203.20"/>
        <lane id=":B0A0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="244.00,203.20 241.54,202.70 240.00,201.60 238.46,200.50 236.00,200.00"/>
    </edge>
    <edge id=":B0B1.160.00_0" function="internal">
        <lane id=":B0B1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,356.00 406.40,364.00"/>
        <lane id=":B0B1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,356.00 403.20,364.00"/>
        <lane id=":B0B1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,356.00 402.70,358.46 401.60,360.00 400.50,361.54 400.00,364.00"/>
    </edge>
    <edge id=":B0C0.160.00_0" function="internal">
        <lane id=":B0C0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="556.00,193.60 564.00,193.60"/>
        <lane id=":B0C0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="556.00,196.80 564.00,196.80"/>
        <lane id=":B0C0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="556.00,196.80 558.46,197.30 560.00,198.40 561.54,199.50 564.00,200.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="393.60,412.00 393.25,409.55 392.20,407.80 390.45,406.75 388.00,406.40"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="24.00" shape="393.60,412.00 393.60,388.00"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="24.00" shape="396.80,412.00 396.80,388.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.84" length="6.30" shape="400.00,412.00 400.71,405.74"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" shape="400.00,412.00 400.80,410.80"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.84" length="15.70" shape="400.71,405.74 400.75,405.35 403.00,400.60 406.75,397.75 412.00,396.80"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" shape="400.80,410.80 401.60,410.40 402.40,410.80 403.20,412.00"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" shape="412.00,406.40 409.55,406.75 407.80,407.80 406.75,409.55 406.40,412.00"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="24.00" shape="412.00,406.40 388.00,406.40"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="24.00" shape="412.00,403.20 388.00,403.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.84" length="6.30" shape="412.00,400.00 405.74,399.29"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="1.44" shape="412.00,400.00 410.80,399.20"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="9.84" length="15.70" shape="405.74,399.29 405.35,399.25 400.60,397.00 397.75,393.25 396.80,388.00"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" shape="410.80,399.20 410.40,398.40 410.80,397.60 412.00,396.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.51" length="9.03" shape="406.40,388.00 406.75,390.45 407.80,392.20 409.55,393.25 412.00,393.60"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="24.00" shape="406.40,388.00 406.40,412.00"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="24.00" shape="403.20,388.00 403.20,412.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.84" length="6.30" shape="400.00,388.00 399.29,394.26"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="1.44" shape="400.00,388.00 399.20,389.20"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="9.84" length="15.70" shape="399.29,394.26 399.25,394.65 397.00,399.40 393.25,402.25 388.00,403.20"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="3.65" length="3.23" shape="399.20,389.20 398.40,389.60 397.60,389.20 396.80,388.00"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.51" length="9.03" shape="388.00,393.60 390.45,393.25 392.20,392.20 393.25,390.45 393.60,388.00"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="24.00" shape="388.00,393.60 412.00,393.60"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="24.00" shape="388.00,396.80 412.00,396.80"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.84" length="6.30" shape="388.00,400.00 394.26,400.71"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="1.44" shape="388.00,400.00 389.20,400.80"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="9.84" length="15.70" shape="394.26,400.71 394.65,400.75 399.40,403.00 402.25,406.75 403.20,412.00"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="3.65" length="3.23" shape="389.20,400.80 389.60,401.60 389.20,402.40 388.00,403.20"/>
    </edge>
    <edge id=":B1A1.160.00_0" function="internal">
        <lane id=":B1A1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="244.00,406.40 236.00,406.40"/>
        <lane id=":B1A1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="244.00,403.20 236.00,403.20"/>
        <lane id=":B1A1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="244.00,403.20 241.54,402.70 240.00,401.60 238.46,400.50 236.00,400.00"/>
    </edge>
    <edge id=":B1B0.160.00_0" function="internal">
        <lane id=":B1B0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,244.00 393.60,236.00"/>
        <lane id=":B1B0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,244.00 396.80,236.00"/>
        <lane id=":B1B0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,244.00 397.30,241.54 398.40,240.00 399.50,238.46 400.00,236.00"/>
    </edge>
    <edge id=":B1B2.160.00_0" function="internal">
        <lane id=":B1B2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,556.00 406.40,564.00"/>
        <lane id=":B1B2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,556.00 403.20,564.00"/>
        <lane id=":B1B2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,556.00 402.70,558.46 401.60,560.00 400.50,561.54 400.00,564.00"/>
    </edge>
    <edge id=":B1C1.160.00_0" function="internal">
        <lane id=":B1C1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="556.00,393.60 564.00,393.60"/>
        <lane id=":B1C1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="556.00,396.80 564.00,396.80"/>
        <lane id=":B1C1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="556.00,396.80 558.46,397.30 560.00,398.40 561.54,399.50 564.00,400.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="393.60,612.00 393.25,609.55 392.20,607.80 390.45,606.75 388.00,606.40"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="24.00" shape="393.60,612.00 393.60,588.00"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="24.00" shape="396.80,612.00 396.80,588.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.84" length="6.30" shape="400.00,612.00 400.71,605.74"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" shape="400.00,612.00 400.80,610.80"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.84" length="15.70" shape="400.71,605.74 400.75,605.35 403.00,600.60 406.75,597.75 412.00,596.80"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="400.80,610.80 401.60,610.40 402.40,610.80 403.20,612.00"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="412.00,606.40 409.55,606.75 407.80,607.80 406.75,609.55 406.40,612.00"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="24.00" shape="412.00,606.40 388.00,606.40"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="24.00" shape="412.00,603.20 388.00,603.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.84" length="6.30" shape="412.00,600.00 405.74,599.29"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="1.44" shape="412.00,600.00 410.80,599.20"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="9.84" length="15.70" shape="405.74,599.29 405.35,599.25 400.60,597.00 397.75,593.25 396.80,588.00"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="410.80,599.20 410.40,598.40 410.80,597.60 412.00,596.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" shape="406.40,588.00 406.75,590.45 407.80,592.20 409.55,593.25 412.00,593.60"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="24.00" shape="406.40,588.00 406.40,612.00"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="24.00" shape="403.20,588.00 403.20,612.00"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.84" length="6.30" shape="400.00,588.00 399.29,594.26"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" shape="400.00,588.00 399.20,589.20"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="9.84" length="15.70" shape="399.29,594.26 399.25,594.65 397.00,599.40 393.25,602.25 388.00,603.20"/>
    </edge>
    <edge id=":B2_25" function="internal">
        <lane id=":B2_25_0" index="0" speed="3.65" length="3.23" shape="399.20,589.20 398.40,589.60 397.60,589.20 396.80,588.00"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.51" length="9.03" shape="388.00,593.60 390.45,593.25 392.20,592.20 393.25,590.45 393.60,588.00"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="24.00" shape="388.00,593.60 412.00,593.60"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="24.00" shape="388.00,596.80 412.00,596.80"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.84" length="6.30" shape="388.00,600.00 394.26,600.71"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="1.44" shape="388.00,600.00 389.20,600.80"/>
    </edge>
    <edge id=":B2_26" function="internal">
        <lane id=":B2_26_0" index="0" speed="9.84" length="15.70" shape="394.26,600.71 394.65,600.75 399.40,603.00 402.25,606.75 403.20,612.00"/>
    </edge>
    <edge id=":B2_27" function="internal">
        <lane id=":B2_27_0" index="0" speed="3.65" length="3.23" shape="389.20,600.80 389.60,601.60 389.20,602.40 388.00,603.20"/>
    </edge>
    <edge id=":B2A2.160.00_0" function="internal">
        <lane id=":B2A2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="244.00,606.40 236.00,606.40"/>
        <lane id=":B2A2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="244.00,603.20 236.00,603.20"/>
        <lane id=":B2A2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="244.00,603.20 241.54,602.70 240.00,601.60 238.46,600.50 236.00,600.00"/>
    </edge>
    <edge id=":B2B1.160.00_0" function="internal">
        <lane id=":B2B1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,444.00 393.60,436.00"/>
        <lane id=":B2B1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,444.00 396.80,436.00"/>
        <lane id=":B2B1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,444.00 397.30,441.54 398.40,440.00 399.50,438.46 400.00,436.00"/>
    </edge>
    <edge id=":B2B3.160.00_0" function="internal">
        <lane id=":B2B3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,756.00 406.40,764.00"/>
        <lane id=":B2B3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,756.00 403.20,764.00"/>
        <lane id=":B2B3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,756.00 402.70,758.46 401.60,760.00 400.50,761.54 400.00,764.00"/>
    </edge>
    <edge id=":B2C2.160.00_0" function="internal">
        <lane id=":B2C2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="556.00,593.60 564.00,593.60"/>
        <lane id=":B2C2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="556.00,596.80 564.00,596.80"/>
        <lane id=":B2C2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="556.00,596.80 558.46,597.30 560.00,598.40 561.54,599.50 564.00,600.00"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="393.60,812.00 393.25,809.55 392.20,807.80 390.45,806.75 388.00,806.40"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="24.00" shape="393.60,812.00 393.60,788.00"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="24.00" shape="396.80,812.00 396.80,788.00"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.84" length="6.30" shape="400.00,812.00 400.71,805.74"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="3.65" length="1.44" shape="400.00,812.00 400.80,810.80"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="9.84" length="15.70" shape="400.71,805.74 400.75,805.35 403.00,800.60 406.75,797.75 412.00,796.80"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="3.65" length="3.23" shape="400.80,810.80 401.60,810.40 402.40,810.80 403.20,812.00"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="6.51" length="9.03" shape="412.00,806.40 409.55,806.75 407.80,807.80 406.75,809.55 406.40,812.00"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="13.89" length="24.00" shape="412.00,806.40 388.00,806.40"/>
        <lane id=":B3_6_1" index="1" speed="13.89" length="24.00" shape="412.00,803.20 388.00,803.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.84" length="6.30" shape="412.00,800.00 405.74,799.29"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="3.65" length="1.44" shape="412.00,800.00 410.80,799.20"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="9.84" length="15.70" shape="405.74,799.29 405.35,799.25 400.60,797.00 397.75,793.25 396.80,788.00"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" speed="3.65" length="3.23" shape="410.80,799.20 410.40,798.40 410.80,797.60 412.00,796.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="6.51" length="9.03" shape="406.40,788.00 406.75,790.45 407.80,792.20 409.55,793.25 412.00,793.60"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="13.89" length="24.00" shape="406.40,788.00 406.40,812.00"/>
        <lane id=":B3_11_1" index="1" speed="13.89" length="24.00" shape="403.20,788.00 403.20,812.00"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="9.84" length="6.30" shape="400.00,788.00 399.29,794.26"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="3.65" length="1.44" shape="400.00,788.00 399.20,789.20"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="9.84" length="15.70" shape="399.29,794.26 399.25,794.65 397.00,799.40 393.25,802.25 388.00,803.20"/>
    </edge>
    <edge id=":B3_25" function="internal">
        <lane id=":B3_25_0" index="0" speed="3.65" length="3.23" shape="399.20,789.20 398.40,789.60 397.60,789.20 396.80,788.00"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="6.51" length="9.03" shape="388.00,793.60 390.45,793.25 392.20,792.20 393.25,790.45 393.60,788.00"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="13.89" length="24.00" shape="388.00,793.60 412.00,793.60"/>
        <lane id=":B3_16_1" index="1" speed="13.89" length="24.00" shape="388.00,796.80 412.00,796.80"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.84" length="6.30" shape="388.00,800.00 394.26,800.71"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="3.65" length="1.44" shape="388.00,800.00 389.20,800.80"/>
    </edge>
    <edge id=":B3_26" function="internal">
        <lane id=":B3_26_0" index="0" speed="9.84" length="15.70" shape="394.26,800.71 394.65,800.75 399.40,803.00 402.25,806.75 403.20,812.00"/>
    </edge>
    <edge id=":B3_27" function="internal">
        <lane id=":B3_27_0" index="0" speed="3.65" length="3.23" shape="389.20,800.80 389.60,801.60 389.20,802.40 388.00,803.20"/>
    </edge>
    <edge id=":B3A3.160.00_0" function="internal">
        <lane id=":B3A3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="244.00,806.40 236.00,806.40"/>
        <lane id=":B3A3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="244.00,803.20 236.00,803.20"/>
        <lane id=":B3A3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="244.00,803.20 241.54,802.70 240.00,801.60 238.46,800.50 236.00,800.00"/>
    </edge>
    <edge id=":B3B2.160.00_0" function="internal">
        <lane id=":B3B2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,644.00 393.60,636.00"/>
        <lane id=":B3B2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,644.00 396.80,636.00"/>
        <lane id=":B3B2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,644.00 397.30,641.54 398.40,640.00 399.50,638.46 400.00,636.00"/>
    </edge>
    <edge id=":B3B4.160.00_0" function="internal">
        <lane id=":B3B4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,956.00 406.40,964.00"/>
        <lane id=":B3B4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,956.00 403.20,964.00"/>
        <lane id=":B3B4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,956.00 402.70,958.46 401.60,960.00 400.50,961.54 400.00,964.00"/>
    </edge>
    <edge id=":B3C3.160.00_0" function="internal">
        <lane id=":B3C3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="556.00,793.60 564.00,793.60"/>
        <lane id=":B3C3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="556.00,796.80 564.00,796.80"/>
        <lane id=":B3C3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="556.00,796.80 558.46,797.30 560.00,798.40 561.54,799.50 564.00,800.00"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="393.60,1012.00 393.25,1009.55 392.20,1007.80 390.45,1006.75 388.00,1006.40"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="24.00" shape="393.60,1012.00 393.60,988.00"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="24.00" shape="396.80,1012.00 396.80,988.00"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.84" length="6.30" shape="400.00,1012.00 400.71,1005.74"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="3.65" length="1.44" shape="400.00,1012.00 400.80,1010.80"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" speed="9.84" length="15.70" shape="400.71,1005.74 400.75,1005.35 403.00,1000.60 406.75,997.75 412.00,996.80"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" speed="3.65" length="3.23" shape="400.80,1010.80 401.60,1010.40 402.40,1010.80 403.20,1012.00"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="6.51" length="9.03" shape="412.00,1006.40 409.55,1006.75 407.80,1007.80 406.75,1009.55 406.40,1012.00"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.89" length="24.00" shape="412.00,1006.40 388.00,1006.40"/>
        <lane id=":B4_6_1" index="1" speed="13.89" length="24.00" shape="412.00,1003.20 388.00,1003.20"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.84" length="6.30" shape="412.00,1000.00 405.74,999.29"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="3.65" length="1.44" shape="412.00,1000.00 410.80,999.20"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" speed="9.84" length="15.70" shape="405.74,999.29 405.35,999.25 400.60,997.00 397.75,993.25 396.80,988.00"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" speed="3.65" length="3.23" shape="410.80,999.20 410.40,998.40 410.80,997.60 412.00,996.80"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="6.51" length="9.03" shape="406.40,988.00 406.75,990.45 407.80,992.20 409.55,993.25 412.00,993.60"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="13.89" length="24.00" shape="406.40,988.00 406.40,1012.00"/>
        <lane id=":B4_11_1" index="1" speed="13.89" length="24.00" shape="403.20,988.00 403.20,1012.00"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="9.84" length="6.30" shape="400.00,988.00 399.29,994.26"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="3.65" length="1.44" shape="400.00,988.00 399.20,989.20"/>
    </edge>
    <edge id=":B4_24" function="internal">
        <lane id=":B4_24_0" index="0" speed="9.84" length="15.70" shape="399.29,994.26 399.25,994.65 397.00,999.40 393.25,1002.25 388.00,1003.20"/>
    </edge>
    <edge id=":B4_25" function="internal">
        <lane id=":B4_25_0" index="0" speed="3.65" length="3.23" shape="399.20,989.20 398.40,989.60 397.60,989.20 396.80,988.00"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="6.51" length="9.03" shape="388.00,993.60 390.45,993.25 392.20,992.20 393.25,990.45 393.60,988.00"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="13.89" length="24.00" shape="388.00,993.60 412.00,993.60"/>
        <lane id=":B4_16_1" index="1" speed="13.89" length="24.00" shape="388.00,996.80 412.00,996.80"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.84" length="6.30" shape="388.00,1000.00 394.26,1000.71"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="3.65" length="1.44" shape="388.00,1000.00 389.20,1000.80"/>
    </edge>
    <edge id=":B4_26" function="internal">
        <lane id=":B4_26_0" index="0" speed="9.84" length="15.70" shape="394.26,1000.71 394.65,1000.75 399.40,1003.00 402.25,1006.75 403.20,1012.00"/>
    </edge>
    <edge id=":B4_27" function="internal">
        <lane id=":B4_27_0" index="0" speed="3.65" length="3.23" shape="389.20,1000.80 389.60,1001.60 389.20,1002.40 388.00,1003.20"/>
    </edge>
    <edge id=":B4A4.160.00_0" function="internal">
        <lane id=":B4A4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="244.00,1006.40 236.00,1006.40"/>
        <lane id=":B4A4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="244.00,1003.20 236.00,1003.20"/>
        <lane id=":B4A4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="244.00,1003.20 241.54,1002.70 240.00,1001.60 238.46,1000.50 236.00,1000.00"/>
    </edge>
    <edge id=":B4B3.160.00_0" function="internal">
        <lane id=":B4B3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,844.00 393.60,836.00"/>
        <lane id=":B4B3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,844.00 396.80,836.00"/>
        <lane id=":B4B3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,844.00 397.30,841.54 398.40,840.00 399.50,838.46 400.00,836.00"/>
    </edge>
    <edge id=":B4C4.160.00_0" function="internal">
        <lane id=":B4C4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="556.00,993.60 564.00,993.60"/>
        <lane id=":B4C4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="556.00,996.80 564.00,996.80"/>
        <lane id=":B4C4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="556.00,996.80 558.46,997.30 560.00,998.40 561.54,999.50 564.00,1000.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="593.60,212.00 593.25,209.55 592.20,207.80 590.45,206.75 588.00,206.40"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="24.00" shape="593.60,212.00 593.60,188.00"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="24.00" shape="596.80,212.00 596.80,188.00"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.84" length="6.30" shape="600.00,212.00 600.71,205.74"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="3.65" length="1.44" shape="600.00,212.00 600.80,210.80"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" speed="9.84" length="15.70" shape="600.71,205.74 600.75,205.35 603.00,200.60 606.75,197.75 612.00,196.80"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" speed="3.65" length="3.23" shape="600.80,210.80 601.60,210.40 602.40,210.80 603.20,212.00"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="6.51" length="9.03" shape="612.00,206.40 609.55,206.75 607.80,207.80 606.75,209.55 606.40,212.00"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="24.00" shape="612.00,206.40 588.00,206.40"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="24.00" shape="612.00,203.20 588.00,203.20"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.84" length="6.30" shape="612.00,200.00 605.74,199.29"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="3.65" length="1.44" shape="612.00,200.00 610.80,199.20"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" speed="9.84" length="15.70" shape="605.74,199.29 605.35,199.25 600.60,197.00 597.75,193.25 596.80,188.00"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" speed="3.65" length="3.23" shape="610.80,199.20 610.40,198.40 610.80,197.60 612.00,196.80"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="6.51" length="9.03" shape="606.40,188.00 606.75,190.45 607.80,192.20 609.55,193.25 612.00,193.60"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="13.89" length="24.00" shape="606.40,188.00 606.40,212.00"/>
        <lane id=":C0_11_1" index="1" speed="13.89" length="24.00" shape="603.20,188.00 603.20,212.00"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="9.84" length="6.30" shape="600.00,188.00 599.29,194.26"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="3.65" length="1.44" shape="600.00,188.00 599.20,189.20"/>
    </edge>
    <edge id=":C0_24" function="internal">
        <lane id=":C0_24_0" index="0" speed="9.84" length="15.70" shape="599.29,194.26 599.25,194.65 597.00,199.40 593.25,202.25 588.00,203.20"/>
    </edge>
    <edge id=":C0_25" function="internal">
        <lane id=":C0_25_0" index="0" speed="3.65" length="3.23" shape="599.20,189.20 598.40,189.60 597.60,189.20 596.80,188.00"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="6.51" length="9.03" shape="588.00,193.60 590.45,193.25 592.20,192.20 593.25,190.45 593.60,188.00"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="13.89" length="24.00" shape="588.00,193.60 612.00,193.60"/>
        <lane id=":C0_16_1" index="1" speed="13.89" length="24.00" shape="588.00,196.80 612.00,196.80"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="9.84" length="6.30" shape="588.00,200.00 594.26,200.71"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="3.65" length="1.44" shape="588.00,200.00 589.20,200.80"/>
    </edge>
    <edge id=":C0_26" function="internal">
        <lane id=":C0_26_0" index="0" speed="9.84" length="15.70" shape="594.26,200.71 594.65,200.75 599.40,203.00 602.25,206.75 603.20,212.00"/>
    </edge>
    <edge id=":C0_27" function="internal">
        <lane id=":C0_27_0" index="0" speed="3.65" length="3.23" shape="589.20,200.80 589.60,201.60 589.20,202.40 588.00,203.20"/>
    </edge>
    <edge id=":C0B0.160.00_0" function="internal">
        <lane id=":C0B0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="444.00,206.40 436.00,206.40"/>
        <lane id=":C0B0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="444.00,203.20 436.00,203.20"/>
        <lane id=":C0B0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="444.00,203.20 441.54,202.70 440.00,201.60 438.46,200.50 436.00,200.00"/>
    </edge>
    <edge id=":C0C1.160.00_0" function="internal">
        <lane id=":C0C1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,356.00 606.40,364.00"/>
        <lane id=":C0C1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,356.00 603.20,364.00"/>
        <lane id=":C0C1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,356.00 602.70,358.46 601.60,360.00 600.50,361.54 600.00,364.00"/>
    </edge>
    <edge id=":C0D0.160.00_0" function="internal">
        <lane id=":C0D0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="756.00,193.60 764.00,193.60"/>
        <lane id=":C0D0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="756.00,196.80 764.00,196.80"/>
        <lane id=":C0D0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="756.00,196.80 758.46,197.30 760.00,198.40 761.54,199.50 764.00,200.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="593.60,412.00 593.25,409.55 592.20,407.80 590.45,406.75 588.00,406.40"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="24.00" shape="593.60,412.00 593.60,388.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="24.00" shape="596.80,412.00 596.80,388.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.84" length="6.30" shape="600.00,412.00 600.71,405.74"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" shape="600.00,412.00 600.80,410.80"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="9.84" length="15.70" shape="600.71,405.74 600.75,405.35 603.00,400.60 606.75,397.75 612.00,396.80"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" shape="600.80,410.80 601.60,410.40 602.40,410.80 603.20,412.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" shape="612.00,406.40 609.55,406.75 607.80,407.80 606.75,409.55 606.40,412.00"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="24.00" shape="612.00,406.40 588.00,406.40"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="24.00" shape="612.00,403.20 588.00,403.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.84" length="6.30" shape="612.00,400.00 605.74,399.29"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="1.44" shape="612.00,400.00 610.80,399.20"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="9.84" length="15.70" shape="605.74,399.29 605.35,399.25 600.60,397.00 597.75,393.25 596.80,388.00"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" shape="610.80,399.20 610.40,398.40 610.80,397.60 612.00,396.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.51" length="9.03" shape="606.40,388.00 606.75,390.45 607.80,392.20 609.55,393.25 612.00,393.60"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="24.00" shape="606.40,388.00 606.40,412.00"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="24.00" shape="603.20,388.00 603.20,412.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.84" length="6.30" shape="600.00,388.00 599.29,394.26"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="1.44" shape="600.00,388.00 599.20,389.20"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="9.84" length="15.70" shape="599.29,394.26 599.25,394.65 597.00,399.40 593.25,402.25 588.00,403.20"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="3.65" length="3.23" shape="599.20,389.20 598.40,389.60 597.60,389.20 596.80,388.00"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="6.51" length="9.03" shape="588.00,393.60 590.45,393.25 592.20,392.20 593.25,390.45 593.60,388.00"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="24.00" shape="588.00,393.60 612.00,393.60"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="24.00" shape="588.00,396.80 612.00,396.80"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.84" length="6.30" shape="588.00,400.00 594.26,400.71"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="1.44" shape="588.00,400.00 589.20,400.80"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="9.84" length="15.70" shape="594.26,400.71 594.65,400.75 599.40,403.00 602.25,406.75 603.20,412.00"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="3.65" length="3.23" shape="589.20,400.80 589.60,401.60 589.20,402.40 588.00,403.20"/>
    </edge>
    <edge id=":C1B1.160.00_0" function="internal">
        <lane id=":C1B1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="444.00,406.40 436.00,406.40"/>
        <lane id=":C1B1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="444.00,403.20 436.00,403.20"/>
        <lane id=":C1B1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="444.00,403.20 441.54,402.70 440.00,401.60 438.46,400.50 436.00,400.00"/>
    </edge>
    <edge id=":C1C0.160.00_0" function="internal">
        <lane id=":C1C0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,244.00 593.60,236.00"/>
        <lane id=":C1C0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,244.00 596.80,236.00"/>
        <lane id=":C1C0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,244.00 597.30,241.54 598.40,240.00 599.50,238.46 600.00,236.00"/>
    </edge>
    <edge id=":C1C2.160.00_0" function="internal">
        <lane id=":C1C2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,556.00 606.40,564.00"/>
        <lane id=":C1C2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,556.00 603.20,564.00"/>
        <lane id=":C1C2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,556.00 602.70,558.46 601.60,560.00 600.50,561.54 600.00,564.00"/>
    </edge>
    <edge id=":C1D1.160.00_0" function="internal">
        <lane id=":C1D1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="756.00,393.60 764.00,393.60"/>
        <lane id=":C1D1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="756.00,396.80 764.00,396.80"/>
        <lane id=":C1D1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="756.00,396.80 758.46,397.30 760.00,398.40 761.54,399.50 764.00,400.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="593.60,612.00 593.25,609.55 592.20,607.80 590.45,606.75 588.00,606.40"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="24.00" shape="593.60,612.00 593.60,588.00"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="24.00" shape="596.80,612.00 596.80,588.00"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.84" length="6.30" shape="600.00,612.00 600.71,605.74"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" shape="600.00,612.00 600.80,610.80"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="9.84" length="15.70" shape="600.71,605.74 600.75,605.35 603.00,600.60 606.75,597.75 612.00,596.80"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="600.80,610.80 601.60,610.40 602.40,610.80 603.20,612.00"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="6.51" length="9.03" shape="612.00,606.40 609.55,606.75 607.80,607.80 606.75,609.55 606.40,612.00"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="24.00" shape="612.00,606.40 588.00,606.40"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="24.00" shape="612.00,603.20 588.00,603.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.84" length="6.30" shape="612.00,600.00 605.74,599.29"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="1.44" shape="612.00,600.00 610.80,599.20"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="9.84" length="15.70" shape="605.74,599.29 605.35,599.25 600.60,597.00 597.75,593.25 596.80,588.00"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="610.80,599.20 610.40,598.40 610.80,597.60 612.00,596.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" shape="606.40,588.00 606.75,590.45 607.80,592.20 609.55,593.25 612.00,593.60"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="24.00" shape="606.40,588.00 606.40,612.00"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="24.00" shape="603.20,588.00 603.20,612.00"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.84" length="6.30" shape="600.00,588.00 599.29,594.26"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" shape="600.00,588.00 599.20,589.20"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="9.84" length="15.70" shape="599.29,594.26 599.25,594.65 597.00,599.40 593.25,602.25 588.00,603.20"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" speed="3.65" length="3.23" shape="599.20,589.20 598.40,589.60 597.60,589.20 596.80,588.00"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="6.51" length="9.03" shape="588.00,593.60 590.45,593.25 592.20,592.20 593.25,590.45 593.60,588.00"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="24.00" shape="588.00,593.60 612.00,593.60"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="24.00" shape="588.00,596.80 612.00,596.80"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.84" length="6.30" shape="588.00,600.00 594.26,600.71"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="1.44" shape="588.00,600.00 589.20,600.80"/>
    </edge>
    <edge id=":C2_26" function="internal">
        <lane id=":C2_26_0" index="0" speed="9.84" length="15.70" shape="594.26,600.71 594.65,600.75 599.40,603.00 602.25,606.75 603.20,612.00"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" speed="3.65" length="3.23" shape="589.20,600.80 589.60,601.60 589.20,602.40 588.00,603.20"/>
    </edge>
    <edge id=":C2B2.160.00_0" function="internal">
        <lane id=":C2B2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="444.00,606.40 436.00,606.40"/>
        <lane id=":C2B2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="444.00,603.20 436.00,603.20"/>
        <lane id=":C2B2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="444.00,603.20 441.54,602.70 440.00,601.60 438.46,600.50 436.00,600.00"/>
    </edge>
    <edge id=":C2C1.160.00_0" function="internal">
        <lane id=":C2C1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,444.00 593.60,436.00"/>
        <lane id=":C2C1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,444.00 596.80,436.00"/>
        <lane id=":C2C1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,444.00 597.30,441.54 598.40,440.00 599.50,438.46 600.00,436.00"/>
    </edge>
    <edge id=":C2C3.160.00_0" function="internal">
        <lane id=":C2C3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,756.00 606.40,764.00"/>
        <lane id=":C2C3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,756.00 603.20,764.00"/>
        <lane id=":C2C3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,756.00 602.70,758.46 601.60,760.00 600.50,761.54 600.00,764.00"/>
    </edge>
    <edge id=":C2D2.160.00_0" function="internal">
        <lane id=":C2D2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="756.00,593.60 764.00,593.60"/>
        <lane id=":C2D2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="756.00,596.80 764.00,596.80"/>
        <lane id=":C2D2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="756.00,596.80 758.46,597.30 760.00,598.40 761.54,599.50 764.00,600.00"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="593.60,812.00 593.25,809.55 592.20,807.80 590.45,806.75 588.00,806.40"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="24.00" shape="593.60,812.00 593.60,788.00"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="24.00" shape="596.80,812.00 596.80,788.00"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.84" length="6.30" shape="600.00,812.00 600.71,805.74"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="3.65" length="1.44" shape="600.00,812.00 600.80,810.80"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="9.84" length="15.70" shape="600.71,805.74 600.75,805.35 603.00,800.60 606.75,797.75 612.00,796.80"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="3.65" length="3.23" shape="600.80,810.80 601.60,810.40 602.40,810.80 603.20,812.00"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="6.51" length="9.03" shape="612.00,806.40 609.55,806.75 607.80,807.80 606.75,809.55 606.40,812.00"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="13.89" length="24.00" shape="612.00,806.40 588.00,806.40"/>
        <lane id=":C3_6_1" index="1" speed="13.89" length="24.00" shape="612.00,803.20 588.00,803.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="9.84" length="6.30" shape="612.00,800.00 605.74,799.29"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="3.65" length="1.44" shape="612.00,800.00 610.80,799.20"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="9.84" length="15.70" shape="605.74,799.29 605.35,799.25 600.60,797.00 597.75,793.25 596.80,788.00"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="3.65" length="3.23" shape="610.80,799.20 610.40,798.40 610.80,797.60 612.00,796.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="6.51" length="9.03" shape="606.40,788.00 606.75,790.45 607.80,792.20 609.55,793.25 612.00,793.60"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="24.00" shape="606.40,788.00 606.40,812.00"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="24.00" shape="603.20,788.00 603.20,812.00"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="9.84" length="6.30" shape="600.00,788.00 599.29,794.26"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="3.65" length="1.44" shape="600.00,788.00 599.20,789.20"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="9.84" length="15.70" shape="599.29,794.26 599.25,794.65 597.00,799.40 593.25,802.25 588.00,803.20"/>
    </edge>
    <edge id=":C3_25" function="internal">
        <lane id=":C3_25_0" index="0" speed="3.65" length="3.23" shape="599.20,789.20 598.40,789.60 597.60,789.20 596.80,788.00"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="6.51" length="9.03" shape="588.00,793.60 590.45,793.25 592.20,792.20 593.25,790.45 593.60,788.00"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="13.89" length="24.00" shape="588.00,793.60 612.00,793.60"/>
        <lane id=":C3_16_1" index="1" speed="13.89" length="24.00" shape="588.00,796.80 612.00,796.80"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.84" length="6.30" shape="588.00,800.00 594.26,800.71"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="3.65" length="1.44" shape="588.00,800.00 589.20,800.80"/>
    </edge>
    <edge id=":C3_26" function="internal">
        <lane id=":C3_26_0" index="0" speed="9.84" length="15.70" shape="594.26,800.71 594.65,800.75 599.40,803.00 602.25,806.75 603.20,812.00"/>
    </edge>
    <edge id=":C3_27" function="internal">
        <lane id=":C3_27_0" index="0" speed="3.65" length="3.23" shape="589.20,800.80 589.60,801.60 589.20,802.40 588.00,803.20"/>
    </edge>
    <edge id=":C3B3.160.00_0" function="internal">
        <lane id=":C3B3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="444.00,806.40 436.00,806.40"/>
        <lane id=":C3B3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="444.00,803.20 436.00,803.20"/>
        <lane id=":C3B3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="444.00,803.20 441.54,802.70 440.00,801.60 438.46,800.50 436.00,800.00"/>
    </edge>
    <edge id=":C3C2.160.00_0" function="internal">
        <lane id=":C3C2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,644.00 593.60,636.00"/>
        <lane id=":C3C2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,644.00 596.80,636.00"/>
        <lane id=":C3C2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,644.00 597.30,641.54 598.40,640.00 599.50,638.46 600.00,636.00"/>
    </edge>
    <edge id=":C3C4.160.00_0" function="internal">
        <lane id=":C3C4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,956.00 606.40,964.00"/>
        <lane id=":C3C4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,956.00 603.20,964.00"/>
        <lane id=":C3C4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,956.00 602.70,958.46 601.60,960.00 600.50,961.54 600.00,964.00"/>
    </edge>
    <edge id=":C3D3.160.00_0" function="internal">
        <lane id=":C3D3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="756.00,793.60 764.00,793.60"/>
        <lane id=":C3D3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="756.00,796.80 764.00,796.80"/>
        <lane id=":C3D3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="756.00,796.80 758.46,797.30 760.00,798.40 761.54,799.50 764.00,800.00"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="593.60,1012.00 593.25,1009.55 592.20,1007.80 590.45,1006.75 588.00,1006.40"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="24.00" shape="593.60,1012.00 593.60,988.00"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="24.00" shape="596.80,1012.00 596.80,988.00"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.84" length="6.30" shape="600.00,1012.00 600.71,1005.74"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="3.65" length="1.44" shape="600.00,1012.00 600.80,1010.80"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" speed="9.84" length="15.70" shape="600.71,1005.74 600.75,1005.35 603.00,1000.60 606.75,997.75 612.00,996.80"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" speed="3.65" length="3.23" shape="600.80,1010.80 601.60,1010.40 602.40,1010.80 603.20,1012.00"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="6.51" length="9.03" shape="612.00,1006.40 609.55,1006.75 607.80,1007.80 606.75,1009.55 606.40,1012.00"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="13.89" length="24.00" shape="612.00,1006.40 588.00,1006.40"/>
        <lane id=":C4_6_1" index="1" speed="13.89" length="24.00" shape="612.00,1003.20 588.00,1003.20"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="9.84" length="6.30" shape="612.00,1000.00 605.74,999.29"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="3.65" length="1.44" shape="612.00,1000.00 610.80,999.20"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" speed="9.84" length="15.70" shape="605.74,999.29 605.35,999.25 600.60,997.00 597.75,993.25 596.80,988.00"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" speed="3.65" length="3.23" shape="610.80,999.20 610.40,998.40 610.80,997.60 612.00,996.80"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="6.51" length="9.03" shape="606.40,988.00 606.75,990.45 607.80,992.20 609.55,993.25 612.00,993.60"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="13.89" length="24.00" shape="606.40,988.00 606.40,1012.00"/>
        <lane id=":C4_11_1" index="1" speed="13.89" length="24.00" shape="603.20,988.00 603.20,1012.00"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="9.84" length="6.30" shape="600.00,988.00 599.29,994.26"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="3.65" length="1.44" shape="600.00,988.00 599.20,989.20"/>
    </edge>
    <edge id=":C4_24" function="internal">
        <lane id=":C4_24_0" index="0" speed="9.84" length="15.70" shape="599.29,994.26 599.25,994.65 597.00,999.40 593.25,1002.25 588.00,1003.20"/>
    </edge>
    <edge id=":C4_25" function="internal">
        <lane id=":C4_25_0" index="0" speed="3.65" length="3.23" shape="599.20,989.20 598.40,989.60 597.60,989.20 596.80,988.00"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="6.51" length="9.03" shape="588.00,993.60 590.45,993.25 592.20,992.20 593.25,990.45 593.60,988.00"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="13.89" length="24.00" shape="588.00,993.60 612.00,993.60"/>
        <lane id=":C4_16_1" index="1" speed="13.89" length="24.00" shape="588.00,996.80 612.00,996.80"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.84" length="6.30" shape="588.00,1000.00 594.26,1000.71"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="3.65" length="1.44" shape="588.00,1000.00 589.20,1000.80"/>
    </edge>
    <edge id=":C4_26" function="internal">
        <lane id=":C4_26_0" index="0" speed="9.84" length="15.70" shape="594.26,1000.71 594.65,1000.75 599.40,1003.00 602.25,1006.75 603.20,1012.00"/>
    </edge>
    <edge id=":C4_27" function="internal">
        <lane id=":C4_27_0" index="0" speed="3.65" length="3.23" shape="589.20,1000.80 589.60,1001.60 589.20,1002.40 588.00,1003.20"/>
    </edge>
    <edge id=":C4B4.160.00_0" function="internal">
        <lane id=":C4B4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="444.00,1006.40 436.00,1006.40"/>
        <lane id=":C4B4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="444.00,1003.20 436.00,1003.20"/>
        <lane id=":C4B4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="444.00,1003.20 441.54,1002.70 440.00,1001.60 438.46,1000.50 436.00,1000.00"/>
    </edge>
    <edge id=":C4C3.160.00_0" function="internal">
        <lane id=":C4C3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,844.00 593.60,836.00"/>
        <lane id=":C4C3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,844.00 596.80,836.00"/>
        <lane id=":C4C3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,844.00 597.30,841.54 598.40,840.00 599.50,838.46 600.00,836.00"/>
    </edge>
    <edge id=":C4D4.160.00_0" function="internal">
        <lane id=":C4D4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="756.00,993.60 764.00,993.60"/>
        <lane id=":C4D4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="756.00,996.80 764.00,996.80"/>
        <lane id=":C4D4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="756.00,996.80 758.46,997.30 760.00,998.40 761.54,999.50 764.00,1000.00"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="793.60,212.00 793.25,209.55 792.20,207.80 790.45,206.75 788.00,206.40"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="24.00" shape="793.60,212.00 793.60,188.00"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="24.00" shape="796.80,212.00 796.80,188.00"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.84" length="6.30" shape="800.00,212.00 800.71,205.74"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="3.65" length="1.44" shape="800.00,212.00 800.80,210.80"/>
    </edge>
    <edge id=":D0_20" function="internal">
        <lane id=":D0_20_0" index="0" speed="9.84" length="15.70" shape="800.71,205.74 800.75,205.35 803.00,200.60 806.75,197.75 812.00,196.80"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" speed="3.65" length="3.23" shape="800.80,210.80 801.60,210.40 802.40,210.80 803.20,212.00"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="6.51" length="9.03" shape="812.00,206.40 809.55,206.75 807.80,207.80 806.75,209.55 806.40,212.00"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="24.00" shape="812.00,206.40 788.00,206.40"/>
        <lane id=":D0_6_1" index="1" speed="13.89" length="24.00" shape="812.00,203.20 788.00,203.20"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.84" length="6.30" shape="812.00,200.00 805.74,199.29"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="3.65" length="1.44" shape="812.00,200.00 810.80,199.20"/>
    </edge>
    <edge id=":D0_22" function="internal">
        <lane id=":D0_22_0" index="0" speed="9.84" length="15.70" shape="805.74,199.29 805.35,199.25 800.60,197.00 797.75,193.25 796.80,188.00"/>
    </edge>
    <edge id=":D0_23" function="internal">
        <lane id=":D0_23_0" index="0" speed="3.65" length="3.23" shape="810.80,199.20 810.40,198.40 810.80,197.60 812.00,196.80"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="6.51" length="9.03" shape="806.40,188.00 806.75,190.45 807.80,192.20 809.55,193.25 812.00,193.60"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="13.89" length="24.00" shape="806.40,188.00 806.40,212.00"/>
        <lane id=":D0_11_1" index="1" speed="13.89" length="24.00" shape="803.20,188.00 803.20,212.00"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="9.84" length="6.30" shape="800.00,188.00 799.29,194.26"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="3.65" length="1.44" shape="800.00,188.00 799.20,189.20"/>
    </edge>
    <edge id=":D0_24" function="internal">
        <lane id=":D0_24_0" index="0" speed="9.84" length="15.70" shape="799.29,194.26 799.25,194.65 797.00,199.40 793.25,202.25 788.00,203.20"/>
    </edge>
    <edge id=":D0_25" function="internal">
        <lane id=":D0_25_0" index="0" speed="3.65" length="3.23" shape="799.20,189.20 798.40,189.60 797.60,189.20 796.80,188.00"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="6.51" length="9.03" shape="788.00,193.60 790.45,193.25 792.20,192.20 793.25,190.45 793.60,188.00"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="13.89" length="24.00" shape="788.00,193.60 812.00,193.60"/>
        <lane id=":D0_16_1" index="1" speed="13.89" length="24.00" shape="788.00,196.80 812.00,196.80"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="9.84" length="6.30" shape="788.00,200.00 794.26,200.71"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="3.65" length="1.44" shape="788.00,200.00 789.20,200.80"/>
    </edge>
    <edge id=":D0_26" function="internal">
        <lane id=":D0_26_0" index="0" speed="9.84" length="15.70" shape="794.26,200.71 794.65,200.75 799.40,203.00 802.25,206.75 803.20,212.00"/>
    </edge>
    <edge id=":D0_27" function="internal">
        <lane id=":D0_27_0" index="0" speed="3.65" length="3.23" shape="789.20,200.80 789.60,201.60 789.20,202.40 788.00,203.20"/>
    </edge>
    <edge id=":D0C0.160.00_0" function="internal">
        <lane id=":D0C0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="644.00,206.40 636.00,206.40"/>
        <lane id=":D0C0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="644.00,203.20 636.00,203.20"/>
        <lane id=":D0C0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="644.00,203.20 641.54,202.70 640.00,201.60 638.46,200.50 636.00,200.00"/>
    </edge>
    <edge id=":D0D1.160.00_0" function="internal">
        <lane id=":D0D1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,356.00 806.40,364.00"/>
        <lane id=":D0D1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,356.00 803.20,364.00"/>
        <lane id=":D0D1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,356.00 802.70,358.46 801.60,360.00 800.50,361.54 800.00,364.00"/>
    </edge>
    <edge id=":D0E0.160.00_0" function="internal">
        <lane id=":D0E0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="956.00,193.60 964.00,193.60"/>
        <lane id=":D0E0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="956.00,196.80 964.00,196.80"/>
        <lane id=":D0E0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="956.00,196.80 958.46,197.30 960.00,198.40 961.54,199.50 964.00,200.00"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="793.60,412.00 793.25,409.55 792.20,407.80 790.45,406.75 788.00,406.40"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="24.00" shape="793.60,412.00 793.60,388.00"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="24.00" shape="796.80,412.00 796.80,388.00"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.84" length="6.30" shape="800.00,412.00 800.71,405.74"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="3.65" length="1.44" shape="800.00,412.00 800.80,410.80"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="9.84" length="15.70" shape="800.71,405.74 800.75,405.35 803.00,400.60 806.75,397.75 812.00,396.80"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="3.65" length="3.23" shape="800.80,410.80 801.60,410.40 802.40,410.80 803.20,412.00"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="6.51" length="9.03" shape="812.00,406.40 809.55,406.75 807.80,407.80 806.75,409.55 806.40,412.00"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="13.89" length="24.00" shape="812.00,406.40 788.00,406.40"/>
        <lane id=":D1_6_1" index="1" speed="13.89" length="24.00" shape="812.00,403.20 788.00,403.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="9.84" length="6.30" shape="812.00,400.00 805.74,399.29"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="3.65" length="1.44" shape="812.00,400.00 810.80,399.20"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="9.84" length="15.70" shape="805.74,399.29 805.35,399.25 800.60,397.00 797.75,393.25 796.80,388.00"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="3.65" length="3.23" shape="810.80,399.20 810.40,398.40 810.80,397.60 812.00,396.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="6.51" length="9.03" shape="806.40,388.00 806.75,390.45 807.80,392.20 809.55,393.25 812.00,393.60"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="13.89" length="24.00" shape="806.40,388.00 806.40,412.00"/>
        <lane id=":D1_11_1" index="1" speed="13.89" length="24.00" shape="803.20,388.00 803.20,412.00"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="9.84" length="6.30" shape="800.00,388.00 799.29,394.26"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="3.65" length="1.44" shape="800.00,388.00 799.20,389.20"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="9.84" length="15.70" shape="799.29,394.26 799.25,394.65 797.00,399.40 793.25,402.25 788.00,403.20"/>
    </edge>
    <edge id=":D1_25" function="internal">
        <lane id=":D1_25_0" index="0" speed="3.65" length="3.23" shape="799.20,389.20 798.40,389.60 797.60,389.20 796.80,388.00"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="6.51" length="9.03" shape="788.00,393.60 790.45,393.25 792.20,392.20 793.25,390.45 793.60,388.00"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="13.89" length="24.00" shape="788.00,393.60 812.00,393.60"/>
        <lane id=":D1_16_1" index="1" speed="13.89" length="24.00" shape="788.00,396.80 812.00,396.80"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.84" length="6.30" shape="788.00,400.00 794.26,400.71"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="3.65" length="1.44" shape="788.00,400.00 789.20,400.80"/>
    </edge>
    <edge id=":D1_26" function="internal">
        <lane id=":D1_26_0" index="0" speed="9.84" length="15.70" shape="794.26,400.71 794.65,400.75 799.40,403.00 802.25,406.75 803.20,412.00"/>
    </edge>
    <edge id=":D1_27" function="internal">
        <lane id=":D1_27_0" index="0" speed="3.65" length="3.23" shape="789.20,400.80 789.60,401.60 789.20,402.40 788.00,403.20"/>
    </edge>
    <edge id=":D1C1.160.00_0" function="internal">
        <lane id=":D1C1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="644.00,406.40 636.00,406.40"/>
        <lane id=":D1C1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="644.00,403.20 636.00,403.20"/>
        <lane id=":D1C1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="644.00,403.20 641.54,402.70 640.00,401.60 638.46,400.50 636.00,400.00"/>
    </edge>
    <edge id=":D1D0.160.00_0" function="internal">
        <lane id=":D1D0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,244.00 793.60,236.00"/>
        <lane id=":D1D0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,244.00 796.80,236.00"/>
        <lane id=":D1D0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,244.00 797.30,241.54 798.40,240.00 799.50,238.46 800.00,236.00"/>
    </edge>
    <edge id=":D1D2.160.00_0" function="internal">
        <lane id=":D1D2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,556.00 806.40,564.00"/>
        <lane id=":D1D2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,556.00 803.20,564.00"/>
        <lane id=":D1D2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,556.00 802.70,558.46 801.60,560.00 800.50,561.54 800.00,564.00"/>
    </edge>
    <edge id=":D1E1.160.00_0" function="internal">
        <lane id=":D1E1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="956.00,393.60 964.00,393.60"/>
        <lane id=":D1E1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="956.00,396.80 964.00,396.80"/>
        <lane id=":D1E1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="956.00,396.80 958.46,397.30 960.00,398.40 961.54,399.50 964.00,400.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="793.60,612.00 793.25,609.55 792.20,607.80 790.45,606.75 788.00,606.40"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="24.00" shape="793.60,612.00 793.60,588.00"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="24.00" shape="796.80,612.00 796.80,588.00"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.84" length="6.30" shape="800.00,612.00 800.71,605.74"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="3.65" length="1.44" shape="800.00,612.00 800.80,610.80"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="9.84" length="15.70" shape="800.71,605.74 800.75,605.35 803.00,600.60 806.75,597.75 812.00,596.80"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="3.65" length="3.23" shape="800.80,610.80 801.60,610.40 802.40,610.80 803.20,612.00"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="6.51" length="9.03" shape="812.00,606.40 809.55,606.75 807.80,607.80 806.75,609.55 806.40,612.00"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="13.89" length="24.00" shape="812.00,606.40 788.00,606.40"/>
        <lane id=":D2_6_1" index="1" speed="13.89" length="24.00" shape="812.00,603.20 788.00,603.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="9.84" length="6.30" shape="812.00,600.00 805.74,599.29"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="3.65" length="1.44" shape="812.00,600.00 810.80,599.20"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="9.84" length="15.70" shape="805.74,599.29 805.35,599.25 800.60,597.00 797.75,593.25 796.80,588.00"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="3.65" length="3.23" shape="810.80,599.20 810.40,598.40 810.80,597.60 812.00,596.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="6.51" length="9.03" shape="806.40,588.00 806.75,590.45 807.80,592.20 809.55,593.25 812.00,593.60"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="13.89" length="24.00" shape="806.40,588.00 806.40,612.00"/>
        <lane id=":D2_11_1" index="1" speed="13.89" length="24.00" shape="803.20,588.00 803.20,612.00"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="9.84" length="6.30" shape="800.00,588.00 799.29,594.26"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="3.65" length="1.44" shape="800.00,588.00 799.20,589.20"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="9.84" length="15.70" shape="799.29,594.26 799.25,594.65 797.00,599.40 793.25,602.25 788.00,603.20"/>
    </edge>
    <edge id=":D2_25" function="internal">
        <lane id=":D2_25_0" index="0" speed="3.65" length="3.23" shape="799.20,589.20 798.40,589.60 797.60,589.20 796.80,588.00"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="6.51" length="9.03" shape="788.00,593.60 790.45,593.25 792.20,592.20 793.25,590.45 793.60,588.00"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="13.89" length="24.00" shape="788.00,593.60 812.00,593.60"/>
        <lane id=":D2_16_1" index="1" speed="13.89" length="24.00" shape="788.00,596.80 812.00,596.80"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.84" length="6.30" shape="788.00,600.00 794.26,600.71"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="3.65" length="1.44" shape="788.00,600.00 789.20,600.80"/>
    </edge>
    <edge id=":D2_26" function="internal">
        <lane id=":D2_26_0" index="0" speed="9.84" length="15.70" shape="794.26,600.71 794.65,600.75 799.40,603.00 802.25,606.75 803.20,612.00"/>
    </edge>
    <edge id=":D2_27" function="internal">
        <lane id=":D2_27_0" index="0" speed="3.65" length="3.23" shape="789.20,600.80 789.60,601.60 789.20,602.40 788.00,603.20"/>
    </edge>
    <edge id=":D2C2.160.00_0" function="internal">
        <lane id=":D2C2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="644.00,606.40 636.00,606.40"/>
        <lane id=":D2C2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="644.00,603.20 636.00,603.20"/>
        <lane id=":D2C2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="644.00,603.20 641.54,602.70 640.00,601.60 638.46,600.50 636.00,600.00"/>
    </edge>
    <edge id=":D2D1.160.00_0" function="internal">
        <lane id=":D2D1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,444.00 793.60,436.00"/>
        <lane id=":D2D1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,444.00 796.80,436.00"/>
        <lane id=":D2D1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,444.00 797.30,441.54 798.40,440.00 799.50,438.46 800.00,436.00"/>
    </edge>
    <edge id=":D2D3.160.00_0" function="internal">
        <lane id=":D2D3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,756.00 806.40,764.00"/>
        <lane id=":D2D3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,756.00 803.20,764.00"/>
        <lane id=":D2D3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,756.00 802.70,758.46 801.60,760.00 800.50,761.54 800.00,764.00"/>
    </edge>
    <edge id=":D2E2.160.00_0" function="internal">
        <lane id=":D2E2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="956.00,593.60 964.00,593.60"/>
        <lane id=":D2E2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="956.00,596.80 964.00,596.80"/>
        <lane id=":D2E2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="956.00,596.80 958.46,597.30 960.00,598.40 961.54,599.50 964.00,600.00"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="793.60,812.00 793.25,809.55 792.20,807.80 790.45,806.75 788.00,806.40"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="24.00" shape="793.60,812.00 793.60,788.00"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="24.00" shape="796.80,812.00 796.80,788.00"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.84" length="6.30" shape="800.00,812.00 800.71,805.74"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="3.65" length="1.44" shape="800.00,812.00 800.80,810.80"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="9.84" length="15.70" shape="800.71,805.74 800.75,805.35 803.00,800.60 806.75,797.75 812.00,796.80"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="3.65" length="3.23" shape="800.80,810.80 801.60,810.40 802.40,810.80 803.20,812.00"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="6.51" length="9.03" shape="812.00,806.40 809.55,806.75 807.80,807.80 806.75,809.55 806.40,812.00"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="13.89" length="24.00" shape="812.00,806.40 788.00,806.40"/>
        <lane id=":D3_6_1" index="1" speed="13.89" length="24.00" shape="812.00,803.20 788.00,803.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="9.84" length="6.30" shape="812.00,800.00 805.74,799.29"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="3.65" length="1.44" shape="812.00,800.00 810.80,799.20"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="9.84" length="15.70" shape="805.74,799.29 805.35,799.25 800.60,797.00 797.75,793.25 796.80,788.00"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="3.65" length="3.23" shape="810.80,799.20 810.40,798.40 810.80,797.60 812.00,796.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="6.51" length="9.03" shape="806.40,788.00 806.75,790.45 807.80,792.20 809.55,793.25 812.00,793.60"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="13.89" length="24.00" shape="806.40,788.00 806.40,812.00"/>
        <lane id=":D3_11_1" index="1" speed="13.89" length="24.00" shape="803.20,788.00 803.20,812.00"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="9.84" length="6.30" shape="800.00,788.00 799.29,794.26"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="3.65" length="1.44" shape="800.00,788.00 799.20,789.20"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="9.84" length="15.70" shape="799.29,794.26 799.25,794.65 797.00,799.40 793.25,802.25 788.00,803.20"/>
    </edge>
    <edge id=":D3_25" function="internal">
        <lane id=":D3_25_0" index="0" speed="3.65" length="3.23" shape="799.20,789.20 798.40,789.60 797.60,789.20 796.80,788.00"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="6.51" length="9.03" shape="788.00,793.60 790.45,793.25 792.20,792.20 793.25,790.45 793.60,788.00"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="13.89" length="24.00" shape="788.00,793.60 812.00,793.60"/>
        <lane id=":D3_16_1" index="1" speed="13.89" length="24.00" shape="788.00,796.80 812.00,796.80"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.84" length="6.30" shape="788.00,800.00 794.26,800.71"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="3.65" length="1.44" shape="788.00,800.00 789.20,800.80"/>
    </edge>
    <edge id=":D3_26" function="internal">
        <lane id=":D3_26_0" index="0" speed="9.84" length="15.70" shape="794.26,800.71 794.65,800.75 799.40,803.00 802.25,806.75 803.20,812.00"/>
    </edge>
    <edge id=":D3_27" function="internal">
        <lane id=":D3_27_0" index="0" speed="3.65" length="3.23" shape="789.20,800.80 789.60,801.60 789.20,802.40 788.00,803.20"/>
    </edge>
    <edge id=":D3C3.160.00_0" function="internal">
        <lane id=":D3C3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="644.00,806.40 636.00,806.40"/>
        <lane id=":D3C3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="644.00,803.20 636.00,803.20"/>
        <lane id=":D3C3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="644.00,803.20 641.54,802.70 640.00,801.60 638.46,800.50 636.00,800.00"/>
    </edge>
    <edge id=":D3D2.160.00_0" function="internal">
        <lane id=":D3D2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,644.00 793.60,636.00"/>
        <lane id=":D3D2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,644.00 796.80,636.00"/>
        <lane id=":D3D2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,644.00 797.30,641.54 798.40,640.00 799.50,638.46 800.00,636.00"/>
    </edge>
    <edge id=":D3D4.160.00_0" function="internal">
        <lane id=":D3D4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,956.00 806.40,964.00"/>
        <lane id=":D3D4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,956.00 803.20,964.00"/>
        <lane id=":D3D4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,956.00 802.70,958.46 801.60,960.00 800.50,961.54 800.00,964.00"/>
    </edge>
    <edge id=":D3E3.160.00_0" function="internal">
        <lane id=":D3E3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="956.00,793.60 964.00,793.60"/>
        <lane id=":D3E3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="956.00,796.80 964.00,796.80"/>
        <lane id=":D3E3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="956.00,796.80 958.46,797.30 960.00,798.40 961.54,799.50 964.00,800.00"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="793.60,1012.00 793.25,1009.55 792.20,1007.80 790.45,1006.75 788.00,1006.40"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="24.00" shape="793.60,1012.00 793.60,988.00"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="24.00" shape="796.80,1012.00 796.80,988.00"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.84" length="6.30" shape="800.00,1012.00 800.71,1005.74"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="3.65" length="1.44" shape="800.00,1012.00 800.80,1010.80"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" speed="9.84" length="15.70" shape="800.71,1005.74 800.75,1005.35 803.00,1000.60 806.75,997.75 812.00,996.80"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" speed="3.65" length="3.23" shape="800.80,1010.80 801.60,1010.40 802.40,1010.80 803.20,1012.00"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="6.51" length="9.03" shape="812.00,1006.40 809.55,1006.75 807.80,1007.80 806.75,1009.55 806.40,1012.00"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="13.89" length="24.00" shape="812.00,1006.40 788.00,1006.40"/>
        <lane id=":D4_6_1" index="1" speed="13.89" length="24.00" shape="812.00,1003.20 788.00,1003.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="9.84" length="6.30" shape="812.00,1000.00 805.74,999.29"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="3.65" length="1.44" shape="812.00,1000.00 810.80,999.20"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" speed="9.84" length="15.70" shape="805.74,999.29 805.35,999.25 800.60,997.00 797.75,993.25 796.80,988.00"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" speed="3.65" length="3.23" shape="810.80,999.20 810.40,998.40 810.80,997.60 812.00,996.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="6.51" length="9.03" shape="806.40,988.00 806.75,990.45 807.80,992.20 809.55,993.25 812.00,993.60"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="13.89" length="24.00" shape="806.40,988.00 806.40,1012.00"/>
        <lane id=":D4_11_1" index="1" speed="13.89" length="24.00" shape="803.20,988.00 803.20,1012.00"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="9.84" length="6.30" shape="800.00,988.00 799.29,994.26"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="3.65" length="1.44" shape="800.00,988.00 799.20,989.20"/>
    </edge>
    <edge id=":D4_24" function="internal">
        <lane id=":D4_24_0" index="0" speed="9.84" length="15.70" shape="799.29,994.26 799.25,994.65 797.00,999.40 793.25,1002.25 788.00,1003.20"/>
    </edge>
    <edge id=":D4_25" function="internal">
        <lane id=":D4_25_0" index="0" speed="3.65" length="3.23" shape="799.20,989.20 798.40,989.60 797.60,989.20 796.80,988.00"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="6.51" length="9.03" shape="788.00,993.60 790.45,993.25 792.20,992.20 793.25,990.45 793.60,988.00"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="13.89" length="24.00" shape="788.00,993.60 812.00,993.60"/>
        <lane id=":D4_16_1" index="1" speed="13.89" length="24.00" shape="788.00,996.80 812.00,996.80"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.84" length="6.30" shape="788.00,1000.00 794.26,1000.71"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="3.65" length="1.44" shape="788.00,1000.00 789.20,1000.80"/>
    </edge>
    <edge id=":D4_26" function="internal">
        <lane id=":D4_26_0" index="0" speed="9.84" length="15.70" shape="794.26,1000.71 794.65,1000.75 799.40,1003.00 802.25,1006.75 803.20,1012.00"/>
    </edge>
    <edge id=":D4_27" function="internal">
        <lane id=":D4_27_0" index="0" speed="3.65" length="3.23" shape="789.20,1000.80 789.60,1001.60 789.20,1002.40 788.00,1003.20"/>
    </edge>
    <edge id=":D4C4.160.00_0" function="internal">
        <lane id=":D4C4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="644.00,1006.40 636.00,1006.40"/>
        <lane id=":D4C4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="644.00,1003.20 636.00,1003.20"/>
        <lane id=":D4C4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="644.00,1003.20 641.54,1002.70 640.00,1001.60 638.46,1000.50 636.00,1000.00"/>
    </edge>
    <edge id=":D4D3.160.00_0" function="internal">
        <lane id=":D4D3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,844.00 793.60,836.00"/>
        <lane id=":D4D3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,844.00 796.80,836.00"/>
        <lane id=":D4D3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,844.00 797.30,841.54 798.40,840.00 799.50,838.46 800.00,836.00"/>
    </edge>
    <edge id=":D4E4.160.00_0" function="internal">
        <lane id=":D4E4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="956.00,993.60 964.00,993.60"/>
        <lane id=":D4E4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="956.00,996.80 964.00,996.80"/>
        <lane id=":D4E4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="956.00,996.80 958.46,997.30 960.00,998.40 961.54,999.50 964.00,1000.00"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="993.60,212.00 993.25,209.55 992.20,207.80 990.45,206.75 988.00,206.40"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="24.00" shape="993.60,212.00 993.60,188.00"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="24.00" shape="996.80,212.00 996.80,188.00"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,212.00 1000.71,205.74"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="3.65" length="1.44" shape="1000.00,212.00 1000.80,210.80"/>
    </edge>
    <edge id=":E0_20" function="internal">
        <lane id=":E0_20_0" index="0" speed="9.84" length="15.70" shape="1000.71,205.74 1000.75,205.35 1003.00,200.60 1006.75,197.75 1012.00,196.80"/>
    </edge>
    <edge id=":E0_21" function="internal">
        <lane id=":E0_21_0" index="0" speed="3.65" length="3.23" shape="1000.80,210.80 1001.60,210.40 1002.40,210.80 1003.20,212.00"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="6.51" length="9.03" shape="1012.00,206.40 1009.55,206.75 1007.80,207.80 1006.75,209.55 1006.40,212.00"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="13.89" length="24.00" shape="1012.00,206.40 988.00,206.40"/>
        <lane id=":E0_6_1" index="1" speed="13.89" length="24.00" shape="1012.00,203.20 988.00,203.20"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.84" length="6.30" shape="1012.00,200.00 1005.74,199.29"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="3.65" length="1.44" shape="1012.00,200.00 1010.80,199.20"/>
    </edge>
    <edge id=":E0_22" function="internal">
        <lane id=":E0_22_0" index="0" speed="9.84" length="15.70" shape="1005.74,199.29 1005.35,199.25 1000.60,197.00 997.75,193.25 996.80,188.00"/>
    </edge>
    <edge id=":E0_23" function="internal">
        <lane id=":E0_23_0" index="0" speed="3.65" length="3.23" shape="1010.80,199.20 1010.40,198.40 1010.80,197.60 1012.00,196.80"/>
    </edge>
    <edge id=":E0_10" function="internal">
        <lane id=":E0_10_0" index="0" speed="6.51" length="9.03" shape="1006.40,188.00 1006.75,190.45 1007.80,192.20 1009.55,193.25 1012.00,193.60"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="13.89" length="24.00" shape="1006.40,188.00 1006.40,212.00"/>
        <lane id=":E0_11_1" index="1" speed="13.89" length="24.00" shape="1003.20,188.00 1003.20,212.00"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="9.84" length="6.30" shape="1000.00,188.00 999.29,194.26"/>
    </edge>
    <edge id=":E0_14" function="internal">
        <lane id=":E0_14_0" index="0" speed="3.65" length="1.44" shape="1000.00,188.00 999.20,189.20"/>
    </edge>
    <edge id=":E0_24" function="internal">
        <lane id=":E0_24_0" index="0" speed="9.84" length="15.70" shape="999.29,194.26 999.25,194.65 997.00,199.40 993.25,202.25 988.00,203.20"/>
    </edge>
    <edge id=":E0_25" function="internal">
        <lane id=":E0_25_0" index="0" speed="3.65" length="3.23" shape="999.20,189.20 998.40,189.60 997.60,189.20 996.80,188.00"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="6.51" length="9.03" shape="988.00,193.60 990.45,193.25 992.20,192.20 993.25,190.45 993.60,188.00"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="13.89" length="24.00" shape="988.00,193.60 1012.00,193.60"/>
        <lane id=":E0_16_1" index="1" speed="13.89" length="24.00" shape="988.00,196.80 1012.00,196.80"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" speed="9.84" length="6.30" shape="988.00,200.00 994.26,200.71"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" speed="3.65" length="1.44" shape="988.00,200.00 989.20,200.80"/>
    </edge>
    <edge id=":E0_26" function="internal">
        <lane id=":E0_26_0" index="0" speed="9.84" length="15.70" shape="994.26,200.71 994.65,200.75 999.40,203.00 1002.25,206.75 1003.20,212.00"/>
    </edge>
    <edge id=":E0_27" function="internal">
        <lane id=":E0_27_0" index="0" speed="3.65" length="3.23" shape="989.20,200.80 989.60,201.60 989.20,202.40 988.00,203.20"/>
    </edge>
    <edge id=":E0D0.160.00_0" function="internal">
        <lane id=":E0D0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="844.00,206.40 836.00,206.40"/>
        <lane id=":E0D0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="844.00,203.20 836.00,203.20"/>
        <lane id=":E0D0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="844.00,203.20 841.54,202.70 840.00,201.60 838.46,200.50 836.00,200.00"/>
    </edge>
    <edge id=":E0E1.160.00_0" function="internal">
        <lane id=":E0E1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,356.00 1006.40,364.00"/>
        <lane id=":E0E1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,356.00 1003.20,364.00"/>
        <lane id=":E0E1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,356.00 1002.70,358.46 1001.60,360.00 1000.50,361.54 1000.00,364.00"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="993.60,412.00 993.25,409.55 992.20,407.80 990.45,406.75 988.00,406.40"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="24.00" shape="993.60,412.00 993.60,388.00"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="24.00" shape="996.80,412.00 996.80,388.00"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,412.00 1000.71,405.74"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="3.65" length="1.44" shape="1000.00,412.00 1000.80,410.80"/>
    </edge>
    <edge id=":E1_20" function="internal">
        <lane id=":E1_20_0" index="0" speed="9.84" length="15.70" shape="1000.71,405.74 1000.75,405.35 1003.00,400.60 1006.75,397.75 1012.00,396.80"/>
    </edge>
    <edge id=":E1_21" function="internal">
        <lane id=":E1_21_0" index="0" speed="3.65" length="3.23" shape="1000.80,410.80 1001.60,410.40 1002.40,410.80 1003.20,412.00"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="6.51" length="9.03" shape="1012.00,406.40 1009.55,406.75 1007.80,407.80 1006.75,409.55 1006.40,412.00"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="13.89" length="24.00" shape="1012.00,406.40 988.00,406.40"/>
        <lane id=":E1_6_1" index="1" speed="13.89" length="24.00" shape="1012.00,403.20 988.00,403.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="9.84" length="6.30" shape="1012.00,400.00 1005.74,399.29"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="3.65" length="1.44" shape="1012.00,400.00 1010.80,399.20"/>
    </edge>
    <edge id=":E1_22" function="internal">
        <lane id=":E1_22_0" index="0" speed="9.84" length="15.70" shape="1005.74,399.29 1005.35,399.25 1000.60,397.00 997.75,393.25 996.80,388.00"/>
    </edge>
    <edge id=":E1_23" function="internal">
        <lane id=":E1_23_0" index="0" speed="3.65" length="3.23" shape="1010.80,399.20 1010.40,398.40 1010.80,397.60 1012.00,396.80"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="6.51" length="9.03" shape="1006.40,388.00 1006.75,390.45 1007.80,392.20 1009.55,393.25 1012.00,393.60"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="13.89" length="24.00" shape="1006.40,388.00 1006.40,412.00"/>
        <lane id=":E1_11_1" index="1" speed="13.89" length="24.00" shape="1003.20,388.00 1003.20,412.00"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="9.84" length="6.30" shape="1000.00,388.00 999.29,394.26"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="3.65" length="1.44" shape="1000.00,388.00 999.20,389.20"/>
    </edge>
    <edge id=":E1_24" function="internal">
        <lane id=":E1_24_0" index="0" speed="9.84" length="15.70" shape="999.29,394.26 999.25,394.65 997.00,399.40 993.25,402.25 988.00,403.20"/>
    </edge>
    <edge id=":E1_25" function="internal">
        <lane id=":E1_25_0" index="0" speed="3.65" length="3.23" shape="999.20,389.20 998.40,389.60 997.60,389.20 996.80,388.00"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="6.51" length="9.03" shape="988.00,393.60 990.45,393.25 992.20,392.20 993.25,390.45 993.60,388.00"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="13.89" length="24.00" shape="988.00,393.60 1012.00,393.60"/>
        <lane id=":E1_16_1" index="1" speed="13.89" length="24.00" shape="988.00,396.80 1012.00,396.80"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.84" length="6.30" shape="988.00,400.00 994.26,400.71"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="3.65" length="1.44" shape="988.00,400.00 989.20,400.80"/>
    </edge>
    <edge id=":E1_26" function="internal">
        <lane id=":E1_26_0" index="0" speed="9.84" length="15.70" shape="994.26,400.71 994.65,400.75 999.40,403.00 1002.25,406.75 1003.20,412.00"/>
    </edge>
    <edge id=":E1_27" function="internal">
        <lane id=":E1_27_0" index="0" speed="3.65" length="3.23" shape="989.20,400.80 989.60,401.60 989.20,402.40 988.00,403.20"/>
    </edge>
    <edge id=":E1D1.160.00_0" function="internal">
        <lane id=":E1D1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="844.00,406.40 836.00,406.40"/>
        <lane id=":E1D1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="844.00,403.20 836.00,403.20"/>
        <lane id=":E1D1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="844.00,403.20 841.54,402.70 840.00,401.60 838.46,400.50 836.00,400.00"/>
    </edge>
    <edge id=":E1E0.160.00_0" function="internal">
        <lane id=":E1E0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,244.00 993.60,236.00"/>
        <lane id=":E1E0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,244.00 996.80,236.00"/>
        <lane id=":E1E0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,244.00 997.30,241.54 998.40,240.00 999.50,238.46 1000.00,236.00"/>
    </edge>
    <edge id=":E1E2.160.00_0" function="internal">
        <lane id=":E1E2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,556.00 1006.40,564.00"/>
        <lane id=":E1E2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,556.00 1003.20,564.00"/>
        <lane id=":E1E2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,556.00 1002.70,558.46 1001.60,560.00 1000.50,561.54 1000.00,564.00"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="993.60,612.00 993.25,609.55 992.20,607.80 990.45,606.75 988.00,606.40"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="24.00" shape="993.60,612.00 993.60,588.00"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="24.00" shape="996.80,612.00 996.80,588.00"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,612.00 1000.71,605.74"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="3.65" length="1.44" shape="1000.00,612.00 1000.80,610.80"/>
    </edge>
    <edge id=":E2_20" function="internal">
        <lane id=":E2_20_0" index="0" speed="9.84" length="15.70" shape="1000.71,605.74 1000.75,605.35 1003.00,600.60 1006.75,597.75 1012.00,596.80"/>
    </edge>
    <edge id=":E2_21" function="internal">
        <lane id=":E2_21_0" index="0" speed="3.65" length="3.23" shape="1000.80,610.80 1001.60,610.40 1002.40,610.80 1003.20,612.00"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="6.51" length="9.03" shape="1012.00,606.40 1009.55,606.75 1007.80,607.80 1006.75,609.55 1006.40,612.00"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="13.89" length="24.00" shape="1012.00,606.40 988.00,606.40"/>
        <lane id=":E2_6_1" index="1" speed="13.89" length="24.00" shape="1012.00,603.20 988.00,603.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="9.84" length="6.30" shape="1012.00,600.00 1005.74,599.29"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="3.65" length="1.44" shape="1012.00,600.00 1010.80,599.20"/>
    </edge>
    <edge id=":E2_22" function="internal">
        <lane id=":E2_22_0" index="0" speed="9.84" length="15.70" shape="1005.74,599.29 1005.35,599.25 1000.60,597.00 997.75,593.25 996.80,588.00"/>
    </edge>
    <edge id=":E2_23" function="internal">
        <lane id=":E2_23_0" index="0" speed="3.65" length="3.23" shape="1010.80,599.20 1010.40,598.40 1010.80,597.60 1012.00,596.80"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="6.51" length="9.03" shape="1006.40,588.00 1006.75,590.45 1007.80,592.20 1009.55,593.25 1012.00,593.60"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="13.89" length="24.00" shape="1006.40,588.00 1006.40,612.00"/>
        <lane id=":E2_11_1" index="1" speed="13.89" length="24.00" shape="1003.20,588.00 1003.20,612.00"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="9.84" length="6.30" shape="1000.00,588.00 999.29,594.26"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="3.65" length="1.44" shape="1000.00,588.00 999.20,589.20"/>
    </edge>
    <edge id=":E2_24" function="internal">
        <lane id=":E2_24_0" index="0" speed="9.84" length="15.70" shape="999.29,594.26 999.25,594.65 997.00,599.40 993.25,602.25 988.00,603.20"/>
    </edge>
    <edge id=":E2_25" function="internal">
        <lane id=":E2_25_0" index="0" speed="3.65" length="3.23" shape="999.20,589.20 998.40,589.60 997.60,589.20 996.80,588.00"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="6.51" length="9.03" shape="988.00,593.60 990.45,593.25 992.20,592.20 993.25,590.45 993.60,588.00"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="13.89" length="24.00" shape="988.00,593.60 1012.00,593.60"/>
        <lane id=":E2_16_1" index="1" speed="13.89" length="24.00" shape="988.00,596.80 1012.00,596.80"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.84" length="6.30" shape="988.00,600.00 994.26,600.71"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="3.65" length="1.44" shape="988.00,600.00 989.20,600.80"/>
    </edge>
    <edge id=":E2_26" function="internal">
        <lane id=":E2_26_0" index="0" speed="9.84" length="15.70" shape="994.26,600.71 994.65,600.75 999.40,603.00 1002.25,606.75 1003.20,612.00"/>
    </edge>
    <edge id=":E2_27" function="internal">
        <lane id=":E2_27_0" index="0" speed="3.65" length="3.23" shape="989.20,600.80 989.60,601.60 989.20,602.40 988.00,603.20"/>
    </edge>
    <edge id=":E2D2.160.00_0" function="internal">
        <lane id=":E2D2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="844.00,606.40 836.00,606.40"/>
        <lane id=":E2D2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="844.00,603.20 836.00,603.20"/>
        <lane id=":E2D2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="844.00,603.20 841.54,602.70 840.00,601.60 838.46,600.50 836.00,600.00"/>
    </edge>
    <edge id=":E2E1.160.00_0" function="internal">
        <lane id=":E2E1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,444.00 993.60,436.00"/>
        <lane id=":E2E1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,444.00 996.80,436.00"/>
        <lane id=":E2E1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,444.00 997.30,441.54 998.40,440.00 999.50,438.46 1000.00,436.00"/>
    </edge>
    <edge id=":E2E3.160.00_0" function="internal">
        <lane id=":E2E3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,756.00 1006.40,764.00"/>
        <lane id=":E2E3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,756.00 1003.20,764.00"/>
        <lane id=":E2E3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,756.00 1002.70,758.46 1001.60,760.00 1000.50,761.54 1000.00,764.00"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="993.60,812.00 993.25,809.55 992.20,807.80 990.45,806.75 988.00,806.40"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="24.00" shape="993.60,812.00 993.60,788.00"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="24.00" shape="996.80,812.00 996.80,788.00"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,812.00 1000.71,805.74"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="3.65" length="1.44" shape="1000.00,812.00 1000.80,810.80"/>
    </edge>
    <edge id=":E3_20" function="internal">
        <lane id=":E3_20_0" index="0" speed="9.84" length="15.70" shape="1000.71,805.74 1000.75,805.35 1003.00,800.60 1006.75,797.75 1012.00,796.80"/>
    </edge>
    <edge id=":E3_21" function="internal">
        <lane id=":E3_21_0" index="0" speed="3.65" length="3.23" shape="1000.80,810.80 1001.60,810.40 1002.40,810.80 1003.20,812.00"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="6.51" length="9.03" shape="1012.00,806.40 1009.55,806.75 1007.80,807.80 1006.75,809.55 1006.40,812.00"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="13.89" length="24.00" shape="1012.00,806.40 988.00,806.40"/>
        <lane id=":E3_6_1" index="1" speed="13.89" length="24.00" shape="1012.00,803.20 988.00,803.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="9.84" length="6.30" shape="1012.00,800.00 1005.74,799.29"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="3.65" length="1.44" shape="1012.00,800.00 1010.80,799.20"/>
    </edge>
    <edge id=":E3_22" function="internal">
        <lane id=":E3_22_0" index="0" speed="9.84" length="15.70" shape="1005.74,799.29 1005.35,799.25 1000.60,797.00 997.75,793.25 996.80,788.00"/>
    </edge>
    <edge id=":E3_23" function="internal">
        <lane id=":E3_23_0" index="0" speed="3.65" length="3.23" shape="1010.80,799.20 1010.40,798.40 1010.80,797.60 1012.00,796.80"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="6.51" length="9.03" shape="1006.40,788.00 1006.75,790.45 1007.80,792.20 1009.55,793.25 1012.00,793.60"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="13.89" length="24.00" shape="1006.40,788.00 1006.40,812.00"/>
        <lane id=":E3_11_1" index="1" speed="13.89" length="24.00" shape="1003.20,788.00 1003.20,812.00"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="9.84" length="6.30" shape="1000.00,788.00 999.29,794.26"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="3.65" length="1.44" shape="1000.00,788.00 999.20,789.20"/>
    </edge>
    <edge id=":E3_24" function="internal">
        <lane id=":E3_24_0" index="0" speed="9.84" length="15.70" shape="999.29,794.26 999.25,794.65 997.00,799.40 993.25,802.25 988.00,803.20"/>
    </edge>
    <edge id=":E3_25" function="internal">
        <lane id=":E3_25_0" index="0" speed="3.65" length="3.23" shape="999.20,789.20 998.40,789.60 997.60,789.20 996.80,788.00"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="6.51" length="9.03" shape="988.00,793.60 990.45,793.25 992.20,792.20 993.25,790.45 993.60,788.00"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="13.89" length="24.00" shape="988.00,793.60 1012.00,793.60"/>
        <lane id=":E3_16_1" index="1" speed="13.89" length="24.00" shape="988.00,796.80 1012.00,796.80"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" speed="9.84" length="6.30" shape="988.00,800.00 994.26,800.71"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" speed="3.65" length="1.44" shape="988.00,800.00 989.20,800.80"/>
    </edge>
    <edge id=":E3_26" function="internal">
        <lane id=":E3_26_0" index="0" speed="9.84" length="15.70" shape="994.26,800.71 994.65,800.75 999.40,803.00 1002.25,806.75 1003.20,812.00"/>
    </edge>
    <edge id=":E3_27" function="internal">
        <lane id=":E3_27_0" index="0" speed="3.65" length="3.23" shape="989.20,800.80 989.60,801.60 989.20,802.40 988.00,803.20"/>
    </edge>
    <edge id=":E3D3.160.00_0" function="internal">
        <lane id=":E3D3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="844.00,806.40 836.00,806.40"/>
        <lane id=":E3D3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="844.00,803.20 836.00,803.20"/>
        <lane id=":E3D3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="844.00,803.20 841.54,802.70 840.00,801.60 838.46,800.50 836.00,800.00"/>
    </edge>
    <edge id=":E3E2.160.00_0" function="internal">
        <lane id=":E3E2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,644.00 993.60,636.00"/>
        <lane id=":E3E2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,644.00 996.80,636.00"/>
        <lane id=":E3E2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,644.00 997.30,641.54 998.40,640.00 999.50,638.46 1000.00,636.00"/>
    </edge>
    <edge id=":E3E4.160.00_0" function="internal">
        <lane id=":E3E4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,956.00 1006.40,964.00"/>
        <lane id=":E3E4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,956.00 1003.20,964.00"/>
        <lane id=":E3E4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,956.00 1002.70,958.46 1001.60,960.00 1000.50,961.54 1000.00,964.00"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="993.60,1012.00 993.25,1009.55 992.20,1007.80 990.45,1006.75 988.00,1006.40"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="24.00" shape="993.60,1012.00 993.60,988.00"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="24.00" shape="996.80,1012.00 996.80,988.00"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,1012.00 1000.71,1005.74"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="3.65" length="1.44" shape="1000.00,1012.00 1000.80,1010.80"/>
    </edge>
    <edge id=":E4_20" function="internal">
        <lane id=":E4_20_0" index="0" speed="9.84" length="15.70" shape="1000.71,1005.74 1000.75,1005.35 1003.00,1000.60 1006.75,997.75 1012.00,996.80"/>
    </edge>
    <edge id=":E4_21" function="internal">
        <lane id=":E4_21_0" index="0" speed="3.65" length="3.23" shape="1000.80,1010.80 1001.60,1010.40 1002.40,1010.80 1003.20,1012.00"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="6.51" length="9.03" shape="1012.00,1006.40 1009.55,1006.75 1007.80,1007.80 1006.75,1009.55 1006.40,1012.00"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="13.89" length="24.00" shape="1012.00,1006.40 988.00,1006.40"/>
        <lane id=":E4_6_1" index="1" speed="13.89" length="24.00" shape="1012.00,1003.20 988.00,1003.20"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="9.84" length="6.30" shape="1012.00,1000.00 1005.74,999.29"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="3.65" length="1.44" shape="1012.00,1000.00 1010.80,999.20"/>
    </edge>
    <edge id=":E4_22" function="internal">
        <lane id=":E4_22_0" index="0" speed="9.84" length="15.70" shape="1005.74,999.29 1005.35,999.25 1000.60,997.00 997.75,993.25 996.80,988.00"/>
    </edge>
    <edge id=":E4_23" function="internal">
        <lane id=":E4_23_0" index="0" speed="3.65" length="3.23" shape="1010.80,999.20 1010.40,998.40 1010.80,997.60 1012.00,996.80"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="6.51" length="9.03" shape="1006.40,988.00 1006.75,990.45 1007.80,992.20 1009.55,993.25 1012.00,993.60"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="13.89" length="24.00" shape="1006.40,988.00 1006.40,1012.00"/>
        <lane id=":E4_11_1" index="1" speed="13.89" length="24.00" shape="1003.20,988.00 1003.20,1012.00"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="9.84" length="6.30" shape="1000.00,988.00 999.29,994.26"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="3.65" length="1.44" shape="1000.00,988.00 999.20,989.20"/>
    </edge>
    <edge id=":E4_24" function="internal">
        <lane id=":E4_24_0" index="0" speed="9.84" length="15.70" shape="999.29,994.26 999.25,994.65 997.00,999.40 993.25,1002.25 988.00,1003.20"/>
    </edge>
    <edge id=":E4_25" function="internal">
        <lane id=":E4_25_0" index="0" speed="3.65" length="3.23" shape="999.20,989.20 998.40,989.60 997.60,989.20 996.80,988.00"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="6.51" length="9.03" shape="988.00,993.60 990.45,993.25 992.20,992.20 993.25,990.45 993.60,988.00"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="13.89" length="24.00" shape="988.00,993.60 1012.00,993.60"/>
        <lane id=":E4_16_1" index="1" speed="13.89" length="24.00" shape="988.00,996.80 1012.00,996.80"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" speed="9.84" length="6.30" shape="988.00,1000.00 994.26,1000.71"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" speed="3.65" length="1.44" shape="988.00,1000.00 989.20,1000.80"/>
    </edge>
    <edge id=":E4_26" function="internal">
        <lane id=":E4_26_0" index="0" speed="9.84" length="15.70" shape="994.26,1000.71 994.65,1000.75 999.40,1003.00 1002.25,1006.75 1003.20,1012.00"/>
    </edge>
    <edge id=":E4_27" function="internal">
        <lane id=":E4_27_0" index="0" speed="3.65" length="3.23" shape="989.20,1000.80 989.60,1001.60 989.20,1002.40 988.00,1003.20"/>
    </edge>
    <edge id=":E4D4.160.00_0" function="internal">
        <lane id=":E4D4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="844.00,1006.40 836.00,1006.40"/>
        <lane id=":E4D4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="844.00,1003.20 836.00,1003.20"/>
        <lane id=":E4D4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="844.00,1003.20 841.54,1002.70 840.00,1001.60 838.46,1000.50 836.00,1000.00"/>
    </edge>
    <edge id=":E4E3.160.00_0" function="internal">
        <lane id=":E4E3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,844.00 993.60,836.00"/>
        <lane id=":E4E3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,844.00 996.80,836.00"/>
        <lane id=":E4E3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,844.00 997.30,841.54 998.40,840.00 999.50,838.46 1000.00,836.00"/>
    </edge>
    <edge id=":bottom0_0" function="internal">
        <lane id=":bottom0_0_0" index="0" speed="4.72" length="9.35" shape="196.80,0.00 198.40,-2.40 200.00,-3.20 201.60,-2.40 203.20,-0.00"/>
    </edge>
    <edge id=":bottom0A0.160.00_0" function="internal">
        <lane id=":bottom0A0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,156.00 206.40,164.00"/>
        <lane id=":bottom0A0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,156.00 203.20,164.00"/>
        <lane id=":bottom0A0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,156.00 202.70,158.46 201.60,160.00 200.50,161.54 200.00,164.00"/>
    </edge>
    <edge id=":bottom1_0" function="internal">
        <lane id=":bottom1_0_0" index="0" speed="4.72" length="9.35" shape="396.80,0.00 398.40,-2.40 400.00,-3.20 401.60,-2.40 403.20,-0.00"/>
    </edge>
    <edge id=":bottom1B0.160.00_0" function="internal">
        <lane id=":bottom1B0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,156.00 406.40,164.00"/>
        <lane id=":bottom1B0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,156.00 403.20,164.00"/>
        <lane id=":bottom1B0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,156.00 402.70,158.46 401.60,160.00 400.50,161.54 400.00,164.00"/>
    </edge>
    <edge id=":bottom2_0" function="internal">
        <lane id=":bottom2_0_0" index="0" speed="4.72" length="9.35" shape="596.80,0.00 598.40,-2.40 600.00,-3.20 601.60,-2.40 603.20,-0.00"/>
    </edge>
    <edge id=":bottom2C0.160.00_0" function="internal">
        <lane id=":bottom2C0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,156.00 606.40,164.00"/>
        <lane id=":bottom2C0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,156.00 603.20,164.00"/>
        <lane id=":bottom2C0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,156.00 602.70,158.46 601.60,160.00 600.50,161.54 600.00,164.00"/>
    </edge>
    <edge id=":bottom3_0" function="internal">
        <lane id=":bottom3_0_0" index="0" speed="4.72" length="9.35" shape="796.80,0.00 798.40,-2.40 800.00,-3.20 801.60,-2.40 803.20,-0.00"/>
    </edge>
    <edge id=":bottom3D0.160.00_0" function="internal">
        <lane id=":bottom3D0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,156.00 806.40,164.00"/>
        <lane id=":bottom3D0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,156.00 803.20,164.00"/>
        <lane id=":bottom3D0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,156.00 802.70,158.46 801.60,160.00 800.50,161.54 800.00,164.00"/>
    </edge>
    <edge id=":bottom4_0" function="internal">
        <lane id=":bottom4_0_0" index="0" speed="4.72" length="9.35" shape="996.80,0.00 998.40,-2.40 1000.00,-3.20 1001.60,-2.40 1003.20,-0.00"/>
    </edge>
    <edge id=":bottom4E0.160.00_0" function="internal">
        <lane id=":bottom4E0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,156.00 1006.40,164.00"/>
        <lane id=":bottom4E0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,156.00 1003.20,164.00"/>
        <lane id=":bottom4E0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,156.00 1002.70,158.46 1001.60,160.00 1000.50,161.54 1000.00,164.00"/>
    </edge>
    <edge id=":left0_0" function="internal">
        <lane id=":left0_0_0" index="0" speed="4.72" length="9.35" shape="0.00,203.20 -2.40,201.60 -3.20,200.00 -2.40,198.40 -0.00,196.80"/>
    </edge>
    <edge id=":left0A0.160.00_0" function="internal">
        <lane id=":left0A0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="156.00,193.60 164.00,193.60"/>
        <lane id=":left0A0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="156.00,196.80 164.00,196.80"/>
        <lane id=":left0A0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="156.00,196.80 158.46,197.30 160.00,198.40 161.54,199.50 164.00,200.00"/>
    </edge>
    <edge id=":left1_0" function="internal">
        <lane id=":left1_0_0" index="0" speed="4.72" length="9.35" shape="0.00,403.20 -2.40,401.60 -3.20,400.00 -2.40,398.40 -0.00,396.80"/>
    </edge>
    <edge id=":left1A1.160.00_0" function="internal">
        <lane id=":left1A1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="156.00,393.60 164.00,393.60"/>
        <lane id=":left1A1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="156.00,396.80 164.00,396.80"/>
        <lane id=":left1A1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="156.00,396.80 158.46,397.30 160.00,398.40 161.54,399.50 164.00,400.00"/>
    </edge>
    <edge id=":left2_0" function="internal">
        <lane id=":left2_0_0" index="0" speed="4.72" length="9.35" shape="0.00,603.20 -2.40,601.60 -3.20,600.00 -2.40,598.40 -0.00,596.80"/>
    </edge>
    <edge id=":left2A2.160.00_0" function="internal">
        <lane id=":left2A2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="156.00,593.60 164.00,593.60"/>
        <lane id=":left2A2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="156.00,596.80 164.00,596.80"/>
        <lane id=":left2A2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="156.00,596.80 158.46,597.30 160.00,598.40 161.54,599.50 164.00,600.00"/>
    </edge>
    <edge id=":left3_0" function="internal">
        <lane id=":left3_0_0" index="0" speed="4.72" length="9.35" shape="0.00,803.20 -2.40,801.60 -3.20,800.00 -2.40,798.40 -0.00,796.80"/>
    </edge>
    <edge id=":left3A3.160.00_0" function="internal">
        <lane id=":left3A3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="156.00,793.60 164.00,793.60"/>
        <lane id=":left3A3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="156.00,796.80 164.00,796.80"/>
        <lane id=":left3A3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="156.00,796.80 158.46,797.30 160.00,798.40 161.54,799.50 164.00,800.00"/>
    </edge>
    <edge id=":left4_0" function="internal">
        <lane id=":left4_0_0" index="0" speed="4.72" length="9.35" shape="0.00,1003.20 -2.40,1001.60 -3.20,1000.00 -2.40,998.40 -0.00,996.80"/>
    </edge>
    <edge id=":left4A4.160.00_0" function="internal">
        <lane id=":left4A4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="156.00,993.60 164.00,993.60"/>
        <lane id=":left4A4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="156.00,996.80 164.00,996.80"/>
        <lane id=":left4A4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="156.00,996.80 158.46,997.30 160.00,998.40 161.54,999.50 164.00,1000.00"/>
    </edge>
    <edge id=":right0_0" function="internal">
        <lane id=":right0_0_0" index="0" speed="4.72" length="9.35" shape="1200.00,196.80 1202.40,198.40 1203.20,200.00 1202.40,201.60 1200.00,203.20"/>
    </edge>
    <edge id=":right0E0.160.00_0" function="internal">
        <lane id=":right0E0.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1044.00,206.40 1036.00,206.40"/>
        <lane id=":right0E0.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1044.00,203.20 1036.00,203.20"/>
        <lane id=":right0E0.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1044.00,203.20 1041.54,202.70 1040.00,201.60 1038.46,200.50 1036.00,200.00"/>
    </edge>
    <edge id=":right1_0" function="internal">
        <lane id=":right1_0_0" index="0" speed="4.72" length="9.35" shape="1200.00,396.80 1202.40,398.40 1203.20,400.00 1202.40,401.60 1200.00,403.20"/>
    </edge>
    <edge id=":right1E1.160.00_0" function="internal">
        <lane id=":right1E1.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1044.00,406.40 1036.00,406.40"/>
        <lane id=":right1E1.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1044.00,403.20 1036.00,403.20"/>
        <lane id=":right1E1.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1044.00,403.20 1041.54,402.70 1040.00,401.60 1038.46,400.50 1036.00,400.00"/>
    </edge>
    <edge id=":right2_0" function="internal">
        <lane id=":right2_0_0" index="0" speed="4.72" length="9.35" shape="1200.00,596.80 1202.40,598.40 1203.20,600.00 1202.40,601.60 1200.00,603.20"/>
    </edge>
    <edge id=":right2E2.160.00_0" function="internal">
        <lane id=":right2E2.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1044.00,606.40 1036.00,606.40"/>
        <lane id=":right2E2.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1044.00,603.20 1036.00,603.20"/>
        <lane id=":right2E2.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1044.00,603.20 1041.54,602.70 1040.00,601.60 1038.46,600.50 1036.00,600.00"/>
    </edge>
    <edge id=":right3_0" function="internal">
        <lane id=":right3_0_0" index="0" speed="4.72" length="9.35" shape="1200.00,796.80 1202.40,798.40 1203.20,800.00 1202.40,801.60 1200.00,803.20"/>
    </edge>
    <edge id=":right3E3.160.00_0" function="internal">
        <lane id=":right3E3.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1044.00,806.40 1036.00,806.40"/>
        <lane id=":right3E3.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1044.00,803.20 1036.00,803.20"/>
        <lane id=":right3E3.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1044.00,803.20 1041.54,802.70 1040.00,801.60 1038.46,800.50 1036.00,800.00"/>
    </edge>
    <edge id=":right4_0" function="internal">
        <lane id=":right4_0_0" index="0" speed="4.72" length="9.35" shape="1200.00,996.80 1202.40,998.40 1203.20,1000.00 1202.40,1001.60 1200.00,1003.20"/>
    </edge>
    <edge id=":right4E4.160.00_0" function="internal">
        <lane id=":right4E4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="1044.00,1006.40 1036.00,1006.40"/>
        <lane id=":right4E4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="1044.00,1003.20 1036.00,1003.20"/>
        <lane id=":right4E4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="1044.00,1003.20 1041.54,1002.70 1040.00,1001.60 1038.46,1000.50 1036.00,1000.00"/>
    </edge>
    <edge id=":top0_0" function="internal">
        <lane id=":top0_0_0" index="0" speed="4.72" length="9.35" shape="203.20,1200.00 201.60,1202.40 200.00,1203.20 198.40,1202.40 196.80,1200.00"/>
    </edge>
    <edge id=":top0A4.160.00_0" function="internal">
        <lane id=":top0A4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,1044.00 193.60,1036.00"/>
        <lane id=":top0A4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,1044.00 196.80,1036.00"/>
        <lane id=":top0A4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,1044.00 197.30,1041.54 198.40,1040.00 199.50,1038.46 200.00,1036.00"/>
    </edge>
    <edge id=":top1_0" function="internal">
        <lane id=":top1_0_0" index="0" speed="4.72" length="9.35" shape="403.20,1200.00 401.60,1202.40 400.00,1203.20 398.40,1202.40 396.80,1200.00"/>
    </edge>
    <edge id=":top1B4.160.00_0" function="internal">
        <lane id=":top1B4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,1044.00 393.60,1036.00"/>
        <lane id=":top1B4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,1044.00 396.80,1036.00"/>
        <lane id=":top1B4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,1044.00 397.30,1041.54 398.40,1040.00 399.50,1038.46 400.00,1036.00"/>
    </edge>
    <edge id=":top2_0" function="internal">
        <lane id=":top2_0_0" index="0" speed="4.72" length="9.35" shape="603.20,1200.00 601.60,1202.40 600.00,1203.20 598.40,1202.40 596.80,1200.00"/>
    </edge>
    <edge id=":top2C4.160.00_0" function="internal">
        <lane id=":top2C4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,1044.00 593.60,1036.00"/>
        <lane id=":top2C4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,1044.00 596.80,1036.00"/>
        <lane id=":top2C4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,1044.00 597.30,1041.54 598.40,1040.00 599.50,1038.46 600.00,1036.00"/>
    </edge>
    <edge id=":top3_0" function="internal">
        <lane id=":top3_0_0" index="0" speed="4.72" length="9.35" shape="803.20,1200.00 801.60,1202.40 800.00,1203.20 798.40,1202.40 796.80,1200.00"/>
    </edge>
    <edge id=":top3D4.160.00_0" function="internal">
        <lane id=":top3D4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,1044.00 793.60,1036.00"/>
        <lane id=":top3D4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,1044.00 796.80,1036.00"/>
        <lane id=":top3D4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,1044.00 797.30,1041.54 798.40,1040.00 799.50,1038.46 800.00,1036.00"/>
    </edge>
    <edge id=":top4_0" function="internal">
        <lane id=":top4_0_0" index="0" speed="4.72" length="9.35" shape="1003.20,1200.00 1001.60,1202.40 1000.00,1203.20 998.40,1202.40 996.80,1200.00"/>
    </edge>
    <edge id=":top4E4.160.00_0" function="internal">
        <lane id=":top4E4.160.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,1044.00 993.60,1036.00"/>
        <lane id=":top4E4.160.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,1044.00 996.80,1036.00"/>
        <lane id=":top4E4.160.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,1044.00 997.30,1041.54 998.40,1040.00 999.50,1038.46 1000.00,1036.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.160.00" priority="-1" shape="201.60,200.00 201.60,360.00">
        <lane id="A0A1_0" index="0" speed="13.89" length="144.00" shape="206.40,212.00 206.40,356.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="144.00" shape="203.20,212.00 203.20,356.00"/>
    </edge>
    <edge id="A0A1.160.00" from="A0A1.160.00" to="A1" priority="-1" shape="198.40,360.00 198.40,400.00">
        <lane id="A0A1.160.00_0" index="0" speed="13.89" length="24.00" shape="206.40,364.00 206.40,388.00"/>
        <lane id="A0A1.160.00_1" index="1" speed="13.89" length="24.00" shape="203.20,364.00 203.20,388.00"/>
        <lane id="A0A1.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,364.00 200.00,388.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.160.00" priority="-1" shape="200.00,198.40 360.00,198.40">
        <lane id="A0B0_0" index="0" speed="13.89" length="144.00" shape="212.00,193.60 356.00,193.60"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="144.00" shape="212.00,196.80 356.00,196.80"/>
    </edge>
    <edge id="A0B0.160.00" from="A0B0.160.00" to="B0" priority="-1" shape="360.00,201.60 400.00,201.60">
        <lane id="A0B0.160.00_0" index="0" speed="13.89" length="24.00" shape="364.00,193.60 388.00,193.60"/>
        <lane id="A0B0.160.00_1" index="1" speed="13.89" length="24.00" shape="364.00,196.80 388.00,196.80"/>
        <lane id="A0B0.160.00_2" index="2" speed="13.89" length="24.00" shape="364.00,200.00 388.00,200.00"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1" shape="198.40,200.00 198.40,0.00">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="188.00" shape="193.60,188.00 193.60,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="188.00" shape="196.80,188.00 196.80,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1" shape="200.00,201.60 0.00,201.60">
        <lane id="A0left0_0" index="0" speed="13.89" length="188.00" shape="188.00,206.40 0.00,206.40"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="188.00" shape="188.00,203.20 0.00,203.20"/>
    </edge>
    <edge id="A1A0" from="A1" to="A1A0.160.00" priority="-1" shape="198.40,400.00 198.40,240.00">
        <lane id="A1A0_0" index="0" speed="13.89" length="144.00" shape="193.60,388.00 193.60,244.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="144.00" shape="196.80,388.00 196.80,244.00"/>
    </edge>
    <edge id="A1A0.160.00" from="A1A0.160.00" to="A0" priority="-1" shape="201.60,240.00 201.60,200.00">
        <lane id="A1A0.160.00_0" index="0" speed="13.89" length="24.00" shape="193.60,236.00 193.60,212.00"/>
        <lane id="A1A0.160.00_1" index="1" speed="13.89" length="24.00" shape="196.80,236.00 196.80,212.00"/>
        <lane id="A1A0.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,236.00 200.00,212.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A1A2.160.00" priority="-1" shape="201.60,400.00 201.60,560.00">
        <lane id="A1A2_0" index="0" speed="13.89" length="144.00" shape="206.40,412.00 206.40,556.00"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="144.00" shape="203.20,412.00 203.20,556.00"/>
    </edge>
    <edge id="A1A2.160.00" from="A1A2.160.00" to="A2" priority="-1" shape="198.40,560.00 198.40,600.00">
        <lane id="A1A2.160.00_0" index="0" speed="13.89" length="24.00" shape="206.40,564.00 206.40,588.00"/>
        <lane id="A1A2.160.00_1" index="1" speed="13.89" length="24.00" shape="203.20,564.00 203.20,588.00"/>
        <lane id="A1A2.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,564.00 200.00,588.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.160.00" priority="-1" shape="200.00,398.40 360.00,398.40">
        <lane id="A1B1_0" index="0" speed="13.89" length="144.00" shape="212.00,393.60 356.00,393.60"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="144.00" shape="212.00,396.80 356.00,396.80"/>
    </edge>
    <edge id="A1B1.160.00" from="A1B1.160.00" to="B1" priority="-1" shape="360.00,401.60 400.00,401.60">
        <lane id="A1B1.160.00_0" index="0" speed="13.89" length="24.00" shape="364.00,393.60 388.00,393.60"/>
        <lane id="A1B1.160.00_1" index="1" speed="13.89" length="24.00" shape="364.00,396.80 388.00,396.80"/>
        <lane id="A1B1.160.00_2" index="2" speed="13.89" length="24.00" shape="364.00,400.00 388.00,400.00"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1" shape="200.00,401.60 0.00,401.60">
        <lane id="A1left1_0" index="0" speed="13.89" length="188.00" shape="188.00,406.40 0.00,406.40"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="188.00" shape="188.00,403.20 0.00,403.20"/>
    </edge>
    <edge id="A2A1" from="A2" to="A2A1.160.00" priority="-1" shape="198.40,600.00 198.40,440.00">
        <lane id="A2A1_0" index="0" speed="13.89" length="144.00" shape="193.60,588.00 193.60,444.00"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="144.00" shape="196.80,588.00 196.80,444.00"/>
    </edge>
    <edge id="A2A1.160.00" from="A2A1.160.00" to="A1" priority="-1" shape="201.60,440.00 201.60,400.00">
        <lane id="A2A1.160.00_0" index="0" speed="13.89" length="24.00" shape="193.60,436.00 193.60,412.00"/>
        <lane id="A2A1.160.00_1" index="1" speed="13.89" length="24.00" shape="196.80,436.00 196.80,412.00"/>
        <lane id="A2A1.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,436.00 200.00,412.00"/>
    </edge>
    <edge id="A2A3" from="A2" to="A2A3.160.00" priority="-1" shape="201.60,600.00 201.60,760.00">
        <lane id="A2A3_0" index="0" speed="13.89" length="144.00" shape="206.40,612.00 206.40,756.00"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="144.00" shape="203.20,612.00 203.20,756.00"/>
    </edge>
    <edge id="A2A3.160.00" from="A2A3.160.00" to="A3" priority="-1" shape="198.40,760.00 198.40,800.00">
        <lane id="A2A3.160.00_0" index="0" speed="13.89" length="24.00" shape="206.40,764.00 206.40,788.00"/>
        <lane id="A2A3.160.00_1" index="1" speed="13.89" length="24.00" shape="203.20,764.00 203.20,788.00"/>
        <lane id="A2A3.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,764.00 200.00,788.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="A2B2.160.00" priority="-1" shape="200.00,598.40 360.00,598.40">
        <lane id="A2B2_0" index="0" speed="13.89" length="144.00" shape="212.00,593.60 356.00,593.60"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="144.00" shape="212.00,596.80 356.00,596.80"/>
    </edge>
    <edge id="A2B2.160.00" from="A2B2.160.00" to="B2" priority="-1" shape="360.00,601.60 400.00,601.60">
        <lane id="A2B2.160.00_0" index="0" speed="13.89" length="24.00" shape="364.00,593.60 388.00,593.60"/>
        <lane id="A2B2.160.00_1" index="1" speed="13.89" length="24.00" shape="364.00,596.80 388.00,596.80"/>
        <lane id="A2B2.160.00_2" index="2" speed="13.89" length="24.00" shape="364.00,600.00 388.00,600.00"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1" shape="200.00,601.60 0.00,601.60">
        <lane id="A2left2_0" index="0" speed="13.89" length="188.00" shape="188.00,606.40 0.00,606.40"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="188.00" shape="188.00,603.20 0.00,603.20"/>
    </edge>
    <edge id="A3A2" from="A3" to="A3A2.160.00" priority="-1" shape="198.40,800.00 198.40,640.00">
        <lane id="A3A2_0" index="0" speed="13.89" length="144.00" shape="193.60,788.00 193.60,644.00"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="144.00" shape="196.80,788.00 196.80,644.00"/>
    </edge>
    <edge id="A3A2.160.00" from="A3A2.160.00" to="A2" priority="-1" shape="201.60,640.00 201.60,600.00">
        <lane id="A3A2.160.00_0" index="0" speed="13.89" length="24.00" shape="193.60,636.00 193.60,612.00"/>
        <lane id="A3A2.160.00_1" index="1" speed="13.89" length="24.00" shape="196.80,636.00 196.80,612.00"/>
        <lane id="A3A2.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,636.00 200.00,612.00"/>
    </edge>
    <edge id="A3A4" from="A3" to="A3A4.160.00" priority="-1" shape="201.60,800.00 201.60,960.00">
        <lane id="A3A4_0" index="0" speed="13.89" length="144.00" shape="206.40,812.00 206.40,956.00"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="144.00" shape="203.20,812.00 203.20,956.00"/>
    </edge>
    <edge id="A3A4.160.00" from="A3A4.160.00" to="A4" priority="-1" shape="198.40,960.00 198.40,1000.00">
        <lane id="A3A4.160.00_0" index="0" speed="13.89" length="24.00" shape="206.40,964.00 206.40,988.00"/>
        <lane id="A3A4.160.00_1" index="1" speed="13.89" length="24.00" shape="203.20,964.00 203.20,988.00"/>
        <lane id="A3A4.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,964.00 200.00,988.00"/>
    </edge>
    <edge id="A3B3" from="A3" to="A3B3.160.00" priority="-1" shape="200.00,798.40 360.00,798.40">
        <lane id="A3B3_0" index="0" speed="13.89" length="144.00" shape="212.00,793.60 356.00,793.60"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="144.00" shape="212.00,796.80 356.00,796.80"/>
    </edge>
    <edge id="A3B3.160.00" from="A3B3.160.00" to="B3" priority="-1" shape="360.00,801.60 400.00,801.60">
        <lane id="A3B3.160.00_0" index="0" speed="13.89" length="24.00" shape="364.00,793.60 388.00,793.60"/>
        <lane id="A3B3.160.00_1" index="1" speed="13.89" length="24.00" shape="364.00,796.80 388.00,796.80"/>
        <lane id="A3B3.160.00_2" index="2" speed="13.89" length="24.00" shape="364.00,800.00 388.00,800.00"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1" shape="200.00,801.60 0.00,801.60">
        <lane id="A3left3_0" index="0" speed="13.89" length="188.00" shape="188.00,806.40 0.00,806.40"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="188.00" shape="188.00,803.20 0.00,803.20"/>
    </edge>
    <edge id="A4A3" from="A4" to="A4A3.160.00" priority="-1" shape="198.40,1000.00 198.40,840.00">
        <lane id="A4A3_0" index="0" speed="13.89" length="144.00" shape="193.60,988.00 193.60,844.00"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="144.00" shape="196.80,988.00 196.80,844.00"/>
    </edge>
    <edge id="A4A3.160.00" from="A4A3.160.00" to="A3" priority="-1" shape="201.60,840.00 201.60,800.00">
        <lane id="A4A3.160.00_0" index="0" speed="13.89" length="24.00" shape="193.60,836.00 193.60,812.00"/>
        <lane id="A4A3.160.00_1" index="1" speed="13.89" length="24.00" shape="196.80,836.00 196.80,812.00"/>
        <lane id="A4A3.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,836.00 200.00,812.00"/>
    </edge>
    <edge id="A4B4" from="A4" to="A4B4.160.00" priority="-1" shape="200.00,998.40 360.00,998.40">
        <lane id="A4B4_0" index="0" speed="13.89" length="144.00" shape="212.00,993.60 356.00,993.60"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="144.00" shape="212.00,996.80 356.00,996.80"/>
    </edge>
    <edge id="A4B4.160.00" from="A4B4.160.00" to="B4" priority="-1" shape="360.00,1001.60 400.00,1001.60">
        <lane id="A4B4.160.00_0" index="0" speed="13.89" length="24.00" shape="364.00,993.60 388.00,993.60"/>
        <lane id="A4B4.160.00_1" index="1" speed="13.89" length="24.00" shape="364.00,996.80 388.00,996.80"/>
        <lane id="A4B4.160.00_2" index="2" speed="13.89" length="24.00" shape="364.00,1000.00 388.00,1000.00"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1" shape="200.00,1001.60 0.00,1001.60">
        <lane id="A4left4_0" index="0" speed="13.89" length="188.00" shape="188.00,1006.40 0.00,1006.40"/>
        <lane id="A4left4_1" index="1" speed="13.89" length="188.00" shape="188.00,1003.20 0.00,1003.20"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1" shape="201.60,1000.00 201.60,1200.00">
        <lane id="A4top0_0" index="0" speed="13.89" length="188.00" shape="206.40,1012.00 206.40,1200.00"/>
        <lane id="A4top0_1" index="1" speed="13.89" length="188.00" shape="203.20,1012.00 203.20,1200.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.160.00" priority="-1" shape="400.00,201.60 240.00,201.60">
        <lane id="B0A0_0" index="0" speed="13.89" length="144.00" shape="388.00,206.40 244.00,206.40"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="144.00" shape="388.00,203.20 244.00,203.20"/>
    </edge>
    <edge id="B0A0.160.00" from="B0A0.160.00" to="A0" priority="-1" shape="240.00,198.40 200.00,198.40">
        <lane id="B0A0.160.00_0" index="0" speed="13.89" length="24.00" shape="236.00,206.40 212.00,206.40"/>
        <lane id="B0A0.160.00_1" index="1" speed="13.89" length="24.00" shape="236.00,203.20 212.00,203.20"/>
        <lane id="B0A0.160.00_2" index="2" speed="13.89" length="24.00" shape="236.00,200.00 212.00,200.00"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.160.00" priority="-1" shape="401.60,200.00 401.60,360.00">
        <lane id="B0B1_0" index="0" speed="13.89" length="144.00" shape="406.40,212.00 406.40,356.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="144.00" shape="403.20,212.00 403.20,356.00"/>
    </edge>
    <edge id="B0B1.160.00" from="B0B1.160.00" to="B1" priority="-1" shape="398.40,360.00 398.40,400.00">
        <lane id="B0B1.160.00_0" index="0" speed="13.89" length="24.00" shape="406.40,364.00 406.40,388.00"/>
        <lane id="B0B1.160.00_1" index="1" speed="13.89" length="24.00" shape="403.20,364.00 403.20,388.00"/>
        <lane id="B0B1.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,364.00 400.00,388.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.160.00" priority="-1" shape="400.00,198.40 560.00,198.40">
        <lane id="B0C0_0" index="0" speed="13.89" length="144.00" shape="412.00,193.60 556.00,193.60"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="144.00" shape="412.00,196.80 556.00,196.80"/>
    </edge>
    <edge id="B0C0.160.00" from="B0C0.160.00" to="C0" priority="-1" shape="560.00,201.60 600.00,201.60">
        <lane id="B0C0.160.00_0" index="0" speed="13.89" length="24.00" shape="564.00,193.60 588.00,193.60"/>
        <lane id="B0C0.160.00_1" index="1" speed="13.89" length="24.00" shape="564.00,196.80 588.00,196.80"/>
        <lane id="B0C0.160.00_2" index="2" speed="13.89" length="24.00" shape="564.00,200.00 588.00,200.00"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1" shape="398.40,200.00 398.40,0.00">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="188.00" shape="393.60,188.00 393.60,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="188.00" shape="396.80,188.00 396.80,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.160.00" priority="-1" shape="400.00,401.60 240.00,401.60">
        <lane id="B1A1_0" index="0" speed="13.89" length="144.00" shape="388.00,406.40 244.00,406.40"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="144.00" shape="388.00,403.20 244.00,403.20"/>
    </edge>
    <edge id="B1A1.160.00" from="B1A1.160.00" to="A1" priority="-1" shape="240.00,398.40 200.00,398.40">
        <lane id="B1A1.160.00_0" index="0" speed="13.89" length="24.00" shape="236.00,406.40 212.00,406.40"/>
        <lane id="B1A1.160.00_1" index="1" speed="13.89" length="24.00" shape="236.00,403.20 212.00,403.20"/>
        <lane id="B1A1.160.00_2" index="2" speed="13.89" length="24.00" shape="236.00,400.00 212.00,400.00"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.160.00" priority="-1" shape="398.40,400.00 398.40,240.00">
        <lane id="B1B0_0" index="0" speed="13.89" length="144.00" shape="393.60,388.00 393.60,244.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="144.00" shape="396.80,388.00 396.80,244.00"/>
    </edge>
    <edge id="B1B0.160.00" from="B1B0.160.00" to="B0" priority="-1" shape="401.60,240.00 401.60,200.00">
        <lane id="B1B0.160.00_0" index="0" speed="13.89" length="24.00" shape="393.60,236.00 393.60,212.00"/>
        <lane id="B1B0.160.00_1" index="1" speed="13.89" length="24.00" shape="396.80,236.00 396.80,212.00"/>
        <lane id="B1B0.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,236.00 400.00,212.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.160.00" priority="-1" shape="401.60,400.00 401.60,560.00">
        <lane id="B1B2_0" index="0" speed="13.89" length="144.00" shape="406.40,412.00 406.40,556.00"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="144.00" shape="403.20,412.00 403.20,556.00"/>
    </edge>
    <edge id="B1B2.160.00" from="B1B2.160.00" to="B2" priority="-1" shape="398.40,560.00 398.40,600.00">
        <lane id="B1B2.160.00_0" index="0" speed="13.89" length="24.00" shape="406.40,564.00 406.40,588.00"/>
        <lane id="B1B2.160.00_1" index="1" speed="13.89" length="24.00" shape="403.20,564.00 403.20,588.00"/>
        <lane id="B1B2.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,564.00 400.00,588.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.160.00" priority="-1" shape="400.00,398.40 560.00,398.40">
        <lane id="B1C1_0" index="0" speed="13.89" length="144.00" shape="412.00,393.60 556.00,393.60"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="144.00" shape="412.00,396.80 556.00,396.80"/>
    </edge>
    <edge id="B1C1.160.00" from="B1C1.160.00" to="C1" priority="-1" shape="560.00,401.60 600.00,401.60">
        <lane id="B1C1.160.00_0" index="0" speed="13.89" length="24.00" shape="564.00,393.60 588.00,393.60"/>
        <lane id="B1C1.160.00_1" index="1" speed="13.89" length="24.00" shape="564.00,396.80 588.00,396.80"/>
        <lane id="B1C1.160.00_2" index="2" speed="13.89" length="24.00" shape="564.00,400.00 588.00,400.00"/>
    </edge>
    <edge id="B2A2" from="B2" to="B2A2.160.00" priority="-1" shape="400.00,601.60 240.00,601.60">
        <lane id="B2A2_0" index="0" speed="13.89" length="144.00" shape="388.00,606.40 244.00,606.40"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="144.00" shape="388.00,603.20 244.00,603.20"/>
    </edge>
    <edge id="B2A2.160.00" from="B2A2.160.00" to="A2" priority="-1" shape="240.00,598.40 200.00,598.40">
        <lane id="B2A2.160.00_0" index="0" speed="13.89" length="24.00" shape="236.00,606.40 212.00,606.40"/>
        <lane id="B2A2.160.00_1" index="1" speed="13.89" length="24.00" shape="236.00,603.20 212.00,603.20"/>
        <lane id="B2A2.160.00_2" index="2" speed="13.89" length="24.00" shape="236.00,600.00 212.00,600.00"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.160.00" priority="-1" shape="398.40,600.00 398.40,440.00">
        <lane id="B2B1_0" index="0" speed="13.89" length="144.00" shape="393.60,588.00 393.60,444.00"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="144.00" shape="396.80,588.00 396.80,444.00"/>
    </edge>
    <edge id="B2B1.160.00" from="B2B1.160.00" to="B1" priority="-1" shape="401.60,440.00 401.60,400.00">
        <lane id="B2B1.160.00_0" index="0" speed="13.89" length="24.00" shape="393.60,436.00 393.60,412.00"/>
        <lane id="B2B1.160.00_1" index="1" speed="13.89" length="24.00" shape="396.80,436.00 396.80,412.00"/>
        <lane id="B2B1.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,436.00 400.00,412.00"/>
    </edge>
    <edge id="B2B3" from="B2" to="B2B3.160.00" priority="-1" shape="401.60,600.00 401.60,760.00">
        <lane id="B2B3_0" index="0" speed="13.89" length="144.00" shape="406.40,612.00 406.40,756.00"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="144.00" shape="403.20,612.00 403.20,756.00"/>
    </edge>
    <edge id="B2B3.160.00" from="B2B3.160.00" to="B3" priority="-1" shape="398.40,760.00 398.40,800.00">
        <lane id="B2B3.160.00_0" index="0" speed="13.89" length="24.00" shape="406.40,764.00 406.40,788.00"/>
        <lane id="B2B3.160.00_1" index="1" speed="13.89" length="24.00" shape="403.20,764.00 403.20,788.00"/>
        <lane id="B2B3.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,764.00 400.00,788.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.160.00" priority="-1" shape="400.00,598.40 560.00,598.40">
        <lane id="B2C2_0" index="0" speed="13.89" length="144.00" shape="412.00,593.60 556.00,593.60"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="144.00" shape="412.00,596.80 556.00,596.80"/>
    </edge>
    <edge id="B2C2.160.00" from="B2C2.160.00" to="C2" priority="-1" shape="560.00,601.60 600.00,601.60">
        <lane id="B2C2.160.00_0" index="0" speed="13.89" length="24.00" shape="564.00,593.60 588.00,593.60"/>
        <lane id="B2C2.160.00_1" index="1" speed="13.89" length="24.00" shape="564.00,596.80 588.00,596.80"/>
        <lane id="B2C2.160.00_2" index="2" speed="13.89" length="24.00" shape="564.00,600.00 588.00,600.00"/>
    </edge>
    <edge id="B3A3" from="B3" to="B3A3.160.00" priority="-1" shape="400.00,801.60 240.00,801.60">
        <lane id="B3A3_0" index="0" speed="13.89" length="144.00" shape="388.00,806.40 244.00,806.40"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="144.00" shape="388.00,803.20 244.00,803.20"/>
    </edge>
    <edge id="B3A3.160.00" from="B3A3.160.00" to="A3" priority="-1" shape="240.00,798.40 200.00,798.40">
        <lane id="B3A3.160.00_0" index="0" speed="13.89" length="24.00" shape="236.00,806.40 212.00,806.40"/>
        <lane id="B3A3.160.00_1" index="1" speed="13.89" length="24.00" shape="236.00,803.20 212.00,803.20"/>
        <lane id="B3A3.160.00_2" index="2" speed="13.89" length="24.00" shape="236.00,800.00 212.00,800.00"/>
    </edge>
    <edge id="B3B2" from="B3" to="B3B2.160.00" priority="-1" shape="398.40,800.00 398.40,640.00">
        <lane id="B3B2_0" index="0" speed="13.89" length="144.00" shape="393.60,788.00 393.60,644.00"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="144.00" shape="396.80,788.00 396.80,644.00"/>
    </edge>
    <edge id="B3B2.160.00" from="B3B2.160.00" to="B2" priority="-1" shape="401.60,640.00 401.60,600.00">
        <lane id="B3B2.160.00_0" index="0" speed="13.89" length="24.00" shape="393.60,636.00 393.60,612.00"/>
        <lane id="B3B2.160.00_1" index="1" speed="13.89" length="24.00" shape="396.80,636.00 396.80,612.00"/>
        <lane id="B3B2.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,636.00 400.00,612.00"/>
    </edge>
    <edge id="B3B4" from="B3" to="B3B4.160.00" priority="-1" shape="401.60,800.00 401.60,960.00">
        <lane id="B3B4_0" index="0" speed="13.89" length="144.00" shape="406.40,812.00 406.40,956.00"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="144.00" shape="403.20,812.00 403.20,956.00"/>
    </edge>
    <edge id="B3B4.160.00" from="B3B4.160.00" to="B4" priority="-1" shape="398.40,960.00 398.40,1000.00">
        <lane id="B3B4.160.00_0" index="0" speed="13.89" length="24.00" shape="406.40,964.00 406.40,988.00"/>
        <lane id="B3B4.160.00_1" index="1" speed="13.89" length="24.00" shape="403.20,964.00 403.20,988.00"/>
        <lane id="B3B4.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,964.00 400.00,988.00"/>
    </edge>
    <edge id="B3C3" from="B3" to="B3C3.160.00" priority="-1" shape="400.00,798.40 560.00,798.40">
        <lane id="B3C3_0" index="0" speed="13.89" length="144.00" shape="412.00,793.60 556.00,793.60"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="144.00" shape="412.00,796.80 556.00,796.80"/>
    </edge>
    <edge id="B3C3.160.00" from="B3C3.160.00" to="C3" priority="-1" shape="560.00,801.60 600.00,801.60">
        <lane id="B3C3.160.00_0" index="0" speed="13.89" length="24.00" shape="564.00,793.60 588.00,793.60"/>
        <lane id="B3C3.160.00_1" index="1" speed="13.89" length="24.00" shape="564.00,796.80 588.00,796.80"/>
        <lane id="B3C3.160.00_2" index="2" speed="13.89" length="24.00" shape="564.00,800.00 588.00,800.00"/>
    </edge>
    <edge id="B4A4" from="B4" to="B4A4.160.00" priority="-1" shape="400.00,1001.60 240.00,1001.60">
        <lane id="B4A4_0" index="0" speed="13.89" length="144.00" shape="388.00,1006.40 244.00,1006.40"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="144.00" shape="388.00,1003.20 244.00,1003.20"/>
    </edge>
    <edge id="B4A4.160.00" from="B4A4.160.00" to="A4" priority="-1" shape="240.00,998.40 200.00,998.40">
        <lane id="B4A4.160.00_0" index="0" speed="13.89" length="24.00" shape="236.00,1006.40 212.00,1006.40"/>
        <lane id="B4A4.160.00_1" index="1" speed="13.89" length="24.00" shape="236.00,1003.20 212.00,1003.20"/>
        <lane id="B4A4.160.00_2" index="2" speed="13.89" length="24.00" shape="236.00,1000.00 212.00,1000.00"/>
    </edge>
    <edge id="B4B3" from="B4" to="B4B3.160.00" priority="-1" shape="398.40,1000.00 398.40,840.00">
        <lane id="B4B3_0" index="0" speed="13.89" length="144.00" shape="393.60,988.00 393.60,844.00"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="144.00" shape="396.80,988.00 396.80,844.00"/>
    </edge>
    <edge id="B4B3.160.00" from="B4B3.160.00" to="B3" priority="-1" shape="401.60,840.00 401.60,800.00">
        <lane id="B4B3.160.00_0" index="0" speed="13.89" length="24.00" shape="393.60,836.00 393.60,812.00"/>
        <lane id="B4B3.160.00_1" index="1" speed="13.89" length="24.00" shape="396.80,836.00 396.80,812.00"/>
        <lane id="B4B3.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,836.00 400.00,812.00"/>
    </edge>
    <edge id="B4C4" from="B4" to="B4C4.160.00" priority="-1" shape="400.00,998.40 560.00,998.40">
        <lane id="B4C4_0" index="0" speed="13.89" length="144.00" shape="412.00,993.60 556.00,993.60"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="144.00" shape="412.00,996.80 556.00,996.80"/>
    </edge>
    <edge id="B4C4.160.00" from="B4C4.160.00" to="C4" priority="-1" shape="560.00,1001.60 600.00,1001.60">
        <lane id="B4C4.160.00_0" index="0" speed="13.89" length="24.00" shape="564.00,993.60 588.00,993.60"/>
        <lane id="B4C4.160.00_1" index="1" speed="13.89" length="24.00" shape="564.00,996.80 588.00,996.80"/>
        <lane id="B4C4.160.00_2" index="2" speed="13.89" length="24.00" shape="564.00,1000.00 588.00,1000.00"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1" shape="401.60,1000.00 401.60,1200.00">
        <lane id="B4top1_0" index="0" speed="13.89" length="188.00" shape="406.40,1012.00 406.40,1200.00"/>
        <lane id="B4top1_1" index="1" speed="13.89" length="188.00" shape="403.20,1012.00 403.20,1200.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.160.00" priority="-1" shape="600.00,201.60 440.00,201.60">
        <lane id="C0B0_0" index="0" speed="13.89" length="144.00" shape="588.00,206.40 444.00,206.40"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="144.00" shape="588.00,203.20 444.00,203.20"/>
    </edge>
    <edge id="C0B0.160.00" from="C0B0.160.00" to="B0" priority="-1" shape="440.00,198.40 400.00,198.40">
        <lane id="C0B0.160.00_0" index="0" speed="13.89" length="24.00" shape="436.00,206.40 412.00,206.40"/>
        <lane id="C0B0.160.00_1" index="1" speed="13.89" length="24.00" shape="436.00,203.20 412.00,203.20"/>
        <lane id="C0B0.160.00_2" index="2" speed="13.89" length="24.00" shape="436.00,200.00 412.00,200.00"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.160.00" priority="-1" shape="601.60,200.00 601.60,360.00">
        <lane id="C0C1_0" index="0" speed="13.89" length="144.00" shape="606.40,212.00 606.40,356.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="144.00" shape="603.20,212.00 603.20,356.00"/>
    </edge>
    <edge id="C0C1.160.00" from="C0C1.160.00" to="C1" priority="-1" shape="598.40,360.00 598.40,400.00">
        <lane id="C0C1.160.00_0" index="0" speed="13.89" length="24.00" shape="606.40,364.00 606.40,388.00"/>
        <lane id="C0C1.160.00_1" index="1" speed="13.89" length="24.00" shape="603.20,364.00 603.20,388.00"/>
        <lane id="C0C1.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,364.00 600.00,388.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="C0D0.160.00" priority="-1" shape="600.00,198.40 760.00,198.40">
        <lane id="C0D0_0" index="0" speed="13.89" length="144.00" shape="612.00,193.60 756.00,193.60"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="144.00" shape="612.00,196.80 756.00,196.80"/>
    </edge>
    <edge id="C0D0.160.00" from="C0D0.160.00" to="D0" priority="-1" shape="760.00,201.60 800.00,201.60">
        <lane id="C0D0.160.00_0" index="0" speed="13.89" length="24.00" shape="764.00,193.60 788.00,193.60"/>
        <lane id="C0D0.160.00_1" index="1" speed="13.89" length="24.00" shape="764.00,196.80 788.00,196.80"/>
        <lane id="C0D0.160.00_2" index="2" speed="13.89" length="24.00" shape="764.00,200.00 788.00,200.00"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1" shape="598.40,200.00 598.40,0.00">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="188.00" shape="593.60,188.00 593.60,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="188.00" shape="596.80,188.00 596.80,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.160.00" priority="-1" shape="600.00,401.60 440.00,401.60">
        <lane id="C1B1_0" index="0" speed="13.89" length="144.00" shape="588.00,406.40 444.00,406.40"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="144.00" shape="588.00,403.20 444.00,403.20"/>
    </edge>
    <edge id="C1B1.160.00" from="C1B1.160.00" to="B1" priority="-1" shape="440.00,398.40 400.00,398.40">
        <lane id="C1B1.160.00_0" index="0" speed="13.89" length="24.00" shape="436.00,406.40 412.00,406.40"/>
        <lane id="C1B1.160.00_1" index="1" speed="13.89" length="24.00" shape="436.00,403.20 412.00,403.20"/>
        <lane id="C1B1.160.00_2" index="2" speed="13.89" length="24.00" shape="436.00,400.00 412.00,400.00"/>
    </edge>
    <edge id="C1C0" from="C1" to="C1C0.160.00" priority="-1" shape="598.40,400.00 598.40,240.00">
        <lane id="C1C0_0" index="0" speed="13.89" length="144.00" shape="593.60,388.00 593.60,244.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="144.00" shape="596.80,388.00 596.80,244.00"/>
    </edge>
    <edge id="C1C0.160.00" from="C1C0.160.00" to="C0" priority="-1" shape="601.60,240.00 601.60,200.00">
        <lane id="C1C0.160.00_0" index="0" speed="13.89" length="24.00" shape="593.60,236.00 593.60,212.00"/>
        <lane id="C1C0.160.00_1" index="1" speed="13.89" length="24.00" shape="596.80,236.00 596.80,212.00"/>
        <lane id="C1C0.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,236.00 600.00,212.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.160.00" priority="-1" shape="601.60,400.00 601.60,560.00">
        <lane id="C1C2_0" index="0" speed="13.89" length="144.00" shape="606.40,412.00 606.40,556.00"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="144.00" shape="603.20,412.00 603.20,556.00"/>
    </edge>
    <edge id="C1C2.160.00" from="C1C2.160.00" to="C2" priority="-1" shape="598.40,560.00 598.40,600.00">
        <lane id="C1C2.160.00_0" index="0" speed="13.89" length="24.00" shape="606.40,564.00 606.40,588.00"/>
        <lane id="C1C2.160.00_1" index="1" speed="13.89" length="24.00" shape="603.20,564.00 603.20,588.00"/>
        <lane id="C1C2.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,564.00 600.00,588.00"/>
    </edge>
    <edge id="C1D1" from="C1" to="C1D1.160.00" priority="-1" shape="600.00,398.40 760.00,398.40">
        <lane id="C1D1_0" index="0" speed="13.89" length="144.00" shape="612.00,393.60 756.00,393.60"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="144.00" shape="612.00,396.80 756.00,396.80"/>
    </edge>
    <edge id="C1D1.160.00" from="C1D1.160.00" to="D1" priority="-1" shape="760.00,401.60 800.00,401.60">
        <lane id="C1D1.160.00_0" index="0" speed="13.89" length="24.00" shape="764.00,393.60 788.00,393.60"/>
        <lane id="C1D1.160.00_1" index="1" speed="13.89" length="24.00" shape="764.00,396.80 788.00,396.80"/>
        <lane id="C1D1.160.00_2" index="2" speed="13.89" length="24.00" shape="764.00,400.00 788.00,400.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.160.00" priority="-1" shape="600.00,601.60 440.00,601.60">
        <lane id="C2B2_0" index="0" speed="13.89" length="144.00" shape="588.00,606.40 444.00,606.40"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="144.00" shape="588.00,603.20 444.00,603.20"/>
    </edge>
    <edge id="C2B2.160.00" from="C2B2.160.00" to="B2" priority="-1" shape="440.00,598.40 400.00,598.40">
        <lane id="C2B2.160.00_0" index="0" speed="13.89" length="24.00" shape="436.00,606.40 412.00,606.40"/>
        <lane id="C2B2.160.00_1" index="1" speed="13.89" length="24.00" shape="436.00,603.20 412.00,603.20"/>
        <lane id="C2B2.160.00_2" index="2" speed="13.89" length="24.00" shape="436.00,600.00 412.00,600.00"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.160.00" priority="-1" shape="598.40,600.00 598.40,440.00">
        <lane id="C2C1_0" index="0" speed="13.89" length="144.00" shape="593.60,588.00 593.60,444.00"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="144.00" shape="596.80,588.00 596.80,444.00"/>
    </edge>
    <edge id="C2C1.160.00" from="C2C1.160.00" to="C1" priority="-1" shape="601.60,440.00 601.60,400.00">
        <lane id="C2C1.160.00_0" index="0" speed="13.89" length="24.00" shape="593.60,436.00 593.60,412.00"/>
        <lane id="C2C1.160.00_1" index="1" speed="13.89" length="24.00" shape="596.80,436.00 596.80,412.00"/>
        <lane id="C2C1.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,436.00 600.00,412.00"/>
    </edge>
    <edge id="C2C3" from="C2" to="C2C3.160.00" priority="-1" shape="601.60,600.00 601.60,760.00">
        <lane id="C2C3_0" index="0" speed="13.89" length="144.00" shape="606.40,612.00 606.40,756.00"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="144.00" shape="603.20,612.00 603.20,756.00"/>
    </edge>
    <edge id="C2C3.160.00" from="C2C3.160.00" to="C3" priority="-1" shape="598.40,760.00 598.40,800.00">
        <lane id="C2C3.160.00_0" index="0" speed="13.89" length="24.00" shape="606.40,764.00 606.40,788.00"/>
        <lane id="C2C3.160.00_1" index="1" speed="13.89" length="24.00" shape="603.20,764.00 603.20,788.00"/>
        <lane id="C2C3.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,764.00 600.00,788.00"/>
    </edge>
    <edge id="C2D2" from="C2" to="C2D2.160.00" priority="-1" shape="600.00,598.40 760.00,598.40">
        <lane id="C2D2_0" index="0" speed="13.89" length="144.00" shape="612.00,593.60 756.00,593.60"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="144.00" shape="612.00,596.80 756.00,596.80"/>
    </edge>
    <edge id="C2D2.160.00" from="C2D2.160.00" to="D2" priority="-1" shape="760.00,601.60 800.00,601.60">
        <lane id="C2D2.160.00_0" index="0" speed="13.89" length="24.00" shape="764.00,593.60 788.00,593.60"/>
        <lane id="C2D2.160.00_1" index="1" speed="13.89" length="24.00" shape="764.00,596.80 788.00,596.80"/>
        <lane id="C2D2.160.00_2" index="2" speed="13.89" length="24.00" shape="764.00,600.00 788.00,600.00"/>
    </edge>
    <edge id="C3B3" from="C3" to="C3B3.160.00" priority="-1" shape="600.00,801.60 440.00,801.60">
        <lane id="C3B3_0" index="0" speed="13.89" length="144.00" shape="588.00,806.40 444.00,806.40"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="144.00" shape="588.00,803.20 444.00,803.20"/>
    </edge>
    <edge id="C3B3.160.00" from="C3B3.160.00" to="B3" priority="-1" shape="440.00,798.40 400.00,798.40">
        <lane id="C3B3.160.00_0" index="0" speed="13.89" length="24.00" shape="436.00,806.40 412.00,806.40"/>
        <lane id="C3B3.160.00_1" index="1" speed="13.89" length="24.00" shape="436.00,803.20 412.00,803.20"/>
        <lane id="C3B3.160.00_2" index="2" speed="13.89" length="24.00" shape="436.00,800.00 412.00,800.00"/>
    </edge>
    <edge id="C3C2" from="C3" to="C3C2.160.00" priority="-1" shape="598.40,800.00 598.40,640.00">
        <lane id="C3C2_0" index="0" speed="13.89" length="144.00" shape="593.60,788.00 593.60,644.00"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="144.00" shape="596.80,788.00 596.80,644.00"/>
    </edge>
    <edge id="C3C2.160.00" from="C3C2.160.00" to="C2" priority="-1" shape="601.60,640.00 601.60,600.00">
        <lane id="C3C2.160.00_0" index="0" speed="13.89" length="24.00" shape="593.60,636.00 593.60,612.00"/>
        <lane id="C3C2.160.00_1" index="1" speed="13.89" length="24.00" shape="596.80,636.00 596.80,612.00"/>
        <lane id="C3C2.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,636.00 600.00,612.00"/>
    </edge>
    <edge id="C3C4" from="C3" to="C3C4.160.00" priority="-1" shape="601.60,800.00 601.60,960.00">
        <lane id="C3C4_0" index="0" speed="13.89" length="144.00" shape="606.40,812.00 606.40,956.00"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="144.00" shape="603.20,812.00 603.20,956.00"/>
    </edge>
    <edge id="C3C4.160.00" from="C3C4.160.00" to="C4" priority="-1" shape="598.40,960.00 598.40,1000.00">
        <lane id="C3C4.160.00_0" index="0" speed="13.89" length="24.00" shape="606.40,964.00 606.40,988.00"/>
        <lane id="C3C4.160.00_1" index="1" speed="13.89" length="24.00" shape="603.20,964.00 603.20,988.00"/>
        <lane id="C3C4.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,964.00 600.00,988.00"/>
    </edge>
    <edge id="C3D3" from="C3" to="C3D3.160.00" priority="-1" shape="600.00,798.40 760.00,798.40">
        <lane id="C3D3_0" index="0" speed="13.89" length="144.00" shape="612.00,793.60 756.00,793.60"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="144.00" shape="612.00,796.80 756.00,796.80"/>
    </edge>
    <edge id="C3D3.160.00" from="C3D3.160.00" to="D3" priority="-1" shape="760.00,801.60 800.00,801.60">
        <lane id="C3D3.160.00_0" index="0" speed="13.89" length="24.00" shape="764.00,793.60 788.00,793.60"/>
        <lane id="C3D3.160.00_1" index="1" speed="13.89" length="24.00" shape="764.00,796.80 788.00,796.80"/>
        <lane id="C3D3.160.00_2" index="2" speed="13.89" length="24.00" shape="764.00,800.00 788.00,800.00"/>
    </edge>
    <edge id="C4B4" from="C4" to="C4B4.160.00" priority="-1" shape="600.00,1001.60 440.00,1001.60">
        <lane id="C4B4_0" index="0" speed="13.89" length="144.00" shape="588.00,1006.40 444.00,1006.40"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="144.00" shape="588.00,1003.20 444.00,1003.20"/>
    </edge>
    <edge id="C4B4.160.00" from="C4B4.160.00" to="B4" priority="-1" shape="440.00,998.40 400.00,998.40">
        <lane id="C4B4.160.00_0" index="0" speed="13.89" length="24.00" shape="436.00,1006.40 412.00,1006.40"/>
        <lane id="C4B4.160.00_1" index="1" speed="13.89" length="24.00" shape="436.00,1003.20 412.00,1003.20"/>
        <lane id="C4B4.160.00_2" index="2" speed="13.89" length="24.00" shape="436.00,1000.00 412.00,1000.00"/>
    </edge>
    <edge id="C4C3" from="C4" to="C4C3.160.00" priority="-1" shape="598.40,1000.00 598.40,840.00">
        <lane id="C4C3_0" index="0" speed="13.89" length="144.00" shape="593.60,988.00 593.60,844.00"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="144.00" shape="596.80,988.00 596.80,844.00"/>
    </edge>
    <edge id="C4C3.160.00" from="C4C3.160.00" to="C3" priority="-1" shape="601.60,840.00 601.60,800.00">
        <lane id="C4C3.160.00_0" index="0" speed="13.89" length="24.00" shape="593.60,836.00 593.60,812.00"/>
        <lane id="C4C3.160.00_1" index="1" speed="13.89" length="24.00" shape="596.80,836.00 596.80,812.00"/>
        <lane id="C4C3.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,836.00 600.00,812.00"/>
    </edge>
    <edge id="C4D4" from="C4" to="C4D4.160.00" priority="-1" shape="600.00,998.40 760.00,998.40">
        <lane id="C4D4_0" index="0" speed="13.89" length="144.00" shape="612.00,993.60 756.00,993.60"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="144.00" shape="612.00,996.80 756.00,996.80"/>
    </edge>
    <edge id="C4D4.160.00" from="C4D4.160.00" to="D4" priority="-1" shape="760.00,1001.60 800.00,1001.60">
        <lane id="C4D4.160.00_0" index="0" speed="13.89" length="24.00" shape="764.00,993.60 788.00,993.60"/>
        <lane id="C4D4.160.00_1" index="1" speed="13.89" length="24.00" shape="764.00,996.80 788.00,996.80"/>
        <lane id="C4D4.160.00_2" index="2" speed="13.89" length="24.00" shape="764.00,1000.00 788.00,1000.00"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1" shape="601.60,1000.00 601.60,1200.00">
        <lane id="C4top2_0" index="0" speed="13.89" length="188.00" shape="606.40,1012.00 606.40,1200.00"/>
        <lane id="C4top2_1" index="1" speed="13.89" length="188.00" shape="603.20,1012.00 603.20,1200.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.160.00" priority="-1" shape="800.00,201.60 640.00,201.60">
        <lane id="D0C0_0" index="0" speed="13.89" length="144.00" shape="788.00,206.40 644.00,206.40"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="144.00" shape="788.00,203.20 644.00,203.20"/>
    </edge>
    <edge id="D0C0.160.00" from="D0C0.160.00" to="C0" priority="-1" shape="640.00,198.40 600.00,198.40">
        <lane id="D0C0.160.00_0" index="0" speed="13.89" length="24.00" shape="636.00,206.40 612.00,206.40"/>
        <lane id="D0C0.160.00_1" index="1" speed="13.89" length="24.00" shape="636.00,203.20 612.00,203.20"/>
        <lane id="D0C0.160.00_2" index="2" speed="13.89" length="24.00" shape="636.00,200.00 612.00,200.00"/>
    </edge>
    <edge id="D0D1" from="D0" to="D0D1.160.00" priority="-1" shape="801.60,200.00 801.60,360.00">
        <lane id="D0D1_0" index="0" speed="13.89" length="144.00" shape="806.40,212.00 806.40,356.00"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="144.00" shape="803.20,212.00 803.20,356.00"/>
    </edge>
    <edge id="D0D1.160.00" from="D0D1.160.00" to="D1" priority="-1" shape="798.40,360.00 798.40,400.00">
        <lane id="D0D1.160.00_0" index="0" speed="13.89" length="24.00" shape="806.40,364.00 806.40,388.00"/>
        <lane id="D0D1.160.00_1" index="1" speed="13.89" length="24.00" shape="803.20,364.00 803.20,388.00"/>
        <lane id="D0D1.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,364.00 800.00,388.00"/>
    </edge>
    <edge id="D0E0" from="D0" to="D0E0.160.00" priority="-1" shape="800.00,198.40 960.00,198.40">
        <lane id="D0E0_0" index="0" speed="13.89" length="144.00" shape="812.00,193.60 956.00,193.60"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="144.00" shape="812.00,196.80 956.00,196.80"/>
    </edge>
    <edge id="D0E0.160.00" from="D0E0.160.00" to="E0" priority="-1" shape="960.00,201.60 1000.00,201.60">
        <lane id="D0E0.160.00_0" index="0" speed="13.89" length="24.00" shape="964.00,193.60 988.00,193.60"/>
        <lane id="D0E0.160.00_1" index="1" speed="13.89" length="24.00" shape="964.00,196.80 988.00,196.80"/>
        <lane id="D0E0.160.00_2" index="2" speed="13.89" length="24.00" shape="964.00,200.00 988.00,200.00"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1" shape="798.40,200.00 798.40,0.00">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="188.00" shape="793.60,188.00 793.60,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="188.00" shape="796.80,188.00 796.80,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.160.00" priority="-1" shape="800.00,401.60 640.00,401.60">
        <lane id="D1C1_0" index="0" speed="13.89" length="144.00" shape="788.00,406.40 644.00,406.40"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="144.00" shape="788.00,403.20 644.00,403.20"/>
    </edge>
    <edge id="D1C1.160.00" from="D1C1.160.00" to="C1" priority="-1" shape="640.00,398.40 600.00,398.40">
        <lane id="D1C1.160.00_0" index="0" speed="13.89" length="24.00" shape="636.00,406.40 612.00,406.40"/>
        <lane id="D1C1.160.00_1" index="1" speed="13.89" length="24.00" shape="636.00,403.20 612.00,403.20"/>
        <lane id="D1C1.160.00_2" index="2" speed="13.89" length="24.00" shape="636.00,400.00 612.00,400.00"/>
    </edge>
    <edge id="D1D0" from="D1" to="D1D0.160.00" priority="-1" shape="798.40,400.00 798.40,240.00">
        <lane id="D1D0_0" index="0" speed="13.89" length="144.00" shape="793.60,388.00 793.60,244.00"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="144.00" shape="796.80,388.00 796.80,244.00"/>
    </edge>
    <edge id="D1D0.160.00" from="D1D0.160.00" to="D0" priority="-1" shape="801.60,240.00 801.60,200.00">
        <lane id="D1D0.160.00_0" index="0" speed="13.89" length="24.00" shape="793.60,236.00 793.60,212.00"/>
        <lane id="D1D0.160.00_1" index="1" speed="13.89" length="24.00" shape="796.80,236.00 796.80,212.00"/>
        <lane id="D1D0.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,236.00 800.00,212.00"/>
    </edge>
    <edge id="D1D2" from="D1" to="D1D2.160.00" priority="-1" shape="801.60,400.00 801.60,560.00">
        <lane id="D1D2_0" index="0" speed="13.89" length="144.00" shape="806.40,412.00 806.40,556.00"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="144.00" shape="803.20,412.00 803.20,556.00"/>
    </edge>
    <edge id="D1D2.160.00" from="D1D2.160.00" to="D2" priority="-1" shape="798.40,560.00 798.40,600.00">
        <lane id="D1D2.160.00_0" index="0" speed="13.89" length="24.00" shape="806.40,564.00 806.40,588.00"/>
        <lane id="D1D2.160.00_1" index="1" speed="13.89" length="24.00" shape="803.20,564.00 803.20,588.00"/>
        <lane id="D1D2.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,564.00 800.00,588.00"/>
    </edge>
    <edge id="D1E1" from="D1" to="D1E1.160.00" priority="-1" shape="800.00,398.40 960.00,398.40">
        <lane id="D1E1_0" index="0" speed="13.89" length="144.00" shape="812.00,393.60 956.00,393.60"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="144.00" shape="812.00,396.80 956.00,396.80"/>
    </edge>
    <edge id="D1E1.160.00" from="D1E1.160.00" to="E1" priority="-1" shape="960.00,401.60 1000.00,401.60">
        <lane id="D1E1.160.00_0" index="0" speed="13.89" length="24.00" shape="964.00,393.60 988.00,393.60"/>
        <lane id="D1E1.160.00_1" index="1" speed="13.89" length="24.00" shape="964.00,396.80 988.00,396.80"/>
        <lane id="D1E1.160.00_2" index="2" speed="13.89" length="24.00" shape="964.00,400.00 988.00,400.00"/>
    </edge>
    <edge id="D2C2" from="D2" to="D2C2.160.00" priority="-1" shape="800.00,601.60 640.00,601.60">
        <lane id="D2C2_0" index="0" speed="13.89" length="144.00" shape="788.00,606.40 644.00,606.40"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="144.00" shape="788.00,603.20 644.00,603.20"/>
    </edge>
    <edge id="D2C2.160.00" from="D2C2.160.00" to="C2" priority="-1" shape="640.00,598.40 600.00,598.40">
        <lane id="D2C2.160.00_0" index="0" speed="13.89" length="24.00" shape="636.00,606.40 612.00,606.40"/>
        <lane id="D2C2.160.00_1" index="1" speed="13.89" length="24.00" shape="636.00,603.20 612.00,603.20"/>
        <lane id="D2C2.160.00_2" index="2" speed="13.89" length="24.00" shape="636.00,600.00 612.00,600.00"/>
    </edge>
    <edge id="D2D1" from="D2" to="D2D1.160.00" priority="-1" shape="798.40,600.00 798.40,440.00">
        <lane id="D2D1_0" index="0" speed="13.89" length="144.00" shape="793.60,588.00 793.60,444.00"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="144.00" shape="796.80,588.00 796.80,444.00"/>
    </edge>
    <edge id="D2D1.160.00" from="D2D1.160.00" to="D1" priority="-1" shape="801.60,440.00 801.60,400.00">
        <lane id="D2D1.160.00_0" index="0" speed="13.89" length="24.00" shape="793.60,436.00 793.60,412.00"/>
        <lane id="D2D1.160.00_1" index="1" speed="13.89" length="24.00" shape="796.80,436.00 796.80,412.00"/>
        <lane id="D2D1.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,436.00 800.00,412.00"/>
    </edge>
    <edge id="D2D3" from="D2" to="D2D3.160.00" priority="-1" shape="801.60,600.00 801.60,760.00">
        <lane id="D2D3_0" index="0" speed="13.89" length="144.00" shape="806.40,612.00 806.40,756.00"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="144.00" shape="803.20,612.00 803.20,756.00"/>
    </edge>
    <edge id="D2D3.160.00" from="D2D3.160.00" to="D3" priority="-1" shape="798.40,760.00 798.40,800.00">
        <lane id="D2D3.160.00_0" index="0" speed="13.89" length="24.00" shape="806.40,764.00 806.40,788.00"/>
        <lane id="D2D3.160.00_1" index="1" speed="13.89" length="24.00" shape="803.20,764.00 803.20,788.00"/>
        <lane id="D2D3.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,764.00 800.00,788.00"/>
    </edge>
    <edge id="D2E2" from="D2" to="D2E2.160.00" priority="-1" shape="800.00,598.40 960.00,598.40">
        <lane id="D2E2_0" index="0" speed="13.89" length="144.00" shape="812.00,593.60 956.00,593.60"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="144.00" shape="812.00,596.80 956.00,596.80"/>
    </edge>
    <edge id="D2E2.160.00" from="D2E2.160.00" to="E2" priority="-1" shape="960.00,601.60 1000.00,601.60">
        <lane id="D2E2.160.00_0" index="0" speed="13.89" length="24.00" shape="964.00,593.60 988.00,593.60"/>
        <lane id="D2E2.160.00_1" index="1" speed="13.89" length="24.00" shape="964.00,596.80 988.00,596.80"/>
        <lane id="D2E2.160.00_2" index="2" speed="13.89" length="24.00" shape="964.00,600.00 988.00,600.00"/>
    </edge>
    <edge id="D3C3" from="D3" to="D3C3.160.00" priority="-1" shape="800.00,801.60 640.00,801.60">
        <lane id="D3C3_0" index="0" speed="13.89" length="144.00" shape="788.00,806.40 644.00,806.40"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="144.00" shape="788.00,803.20 644.00,803.20"/>
    </edge>
    <edge id="D3C3.160.00" from="D3C3.160.00" to="C3" priority="-1" shape="640.00,798.40 600.00,798.40">
        <lane id="D3C3.160.00_0" index="0" speed="13.89" length="24.00" shape="636.00,806.40 612.00,806.40"/>
        <lane id="D3C3.160.00_1" index="1" speed="13.89" length="24.00" shape="636.00,803.20 612.00,803.20"/>
        <lane id="D3C3.160.00_2" index="2" speed="13.89" length="24.00" shape="636.00,800.00 612.00,800.00"/>
    </edge>
    <edge id="D3D2" from="D3" to="D3D2.160.00" priority="-1" shape="798.40,800.00 798.40,640.00">
        <lane id="D3D2_0" index="0" speed="13.89" length="144.00" shape="793.60,788.00 793.60,644.00"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="144.00" shape="796.80,788.00 796.80,644.00"/>
    </edge>
    <edge id="D3D2.160.00" from="D3D2.160.00" to="D2" priority="-1" shape="801.60,640.00 801.60,600.00">
        <lane id="D3D2.160.00_0" index="0" speed="13.89" length="24.00" shape="793.60,636.00 793.60,612.00"/>
        <lane id="D3D2.160.00_1" index="1" speed="13.89" length="24.00" shape="796.80,636.00 796.80,612.00"/>
        <lane id="D3D2.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,636.00 800.00,612.00"/>
    </edge>
    <edge id="D3D4" from="D3" to="D3D4.160.00" priority="-1" shape="801.60,800.00 801.60,960.00">
        <lane id="D3D4_0" index="0" speed="13.89" length="144.00" shape="806.40,812.00 806.40,956.00"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="144.00" shape="803.20,812.00 803.20,956.00"/>
    </edge>
    <edge id="D3D4.160.00" from="D3D4.160.00" to="D4" priority="-1" shape="798.40,960.00 798.40,1000.00">
        <lane id="D3D4.160.00_0" index="0" speed="13.89" length="24.00" shape="806.40,964.00 806.40,988.00"/>
        <lane id="D3D4.160.00_1" index="1" speed="13.89" length="24.00" shape="803.20,964.00 803.20,988.00"/>
        <lane id="D3D4.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,964.00 800.00,988.00"/>
    </edge>
    <edge id="D3E3" from="D3" to="D3E3.160.00" priority="-1" shape="800.00,798.40 960.00,798.40">
        <lane id="D3E3_0" index="0" speed="13.89" length="144.00" shape="812.00,793.60 956.00,793.60"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="144.00" shape="812.00,796.80 956.00,796.80"/>
    </edge>
    <edge id="D3E3.160.00" from="D3E3.160.00" to="E3" priority="-1" shape="960.00,801.60 1000.00,801.60">
        <lane id="D3E3.160.00_0" index="0" speed="13.89" length="24.00" shape="964.00,793.60 988.00,793.60"/>
        <lane id="D3E3.160.00_1" index="1" speed="13.89" length="24.00" shape="964.00,796.80 988.00,796.80"/>
        <lane id="D3E3.160.00_2" index="2" speed="13.89" length="24.00" shape="964.00,800.00 988.00,800.00"/>
    </edge>
    <edge id="D4C4" from="D4" to="D4C4.160.00" priority="-1" shape="800.00,1001.60 640.00,1001.60">
        <lane id="D4C4_0" index="0" speed="13.89" length="144.00" shape="788.00,1006.40 644.00,1006.40"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="144.00" shape="788.00,1003.20 644.00,1003.20"/>
    </edge>
    <edge id="D4C4.160.00" from="D4C4.160.00" to="C4" priority="-1" shape="640.00,998.40 600.00,998.40">
        <lane id="D4C4.160.00_0" index="0" speed="13.89" length="24.00" shape="636.00,1006.40 612.00,1006.40"/>
        <lane id="D4C4.160.00_1" index="1" speed="13.89" length="24.00" shape="636.00,1003.20 612.00,1003.20"/>
        <lane id="D4C4.160.00_2" index="2" speed="13.89" length="24.00" shape="636.00,1000.00 612.00,1000.00"/>
    </edge>
    <edge id="D4D3" from="D4" to="D4D3.160.00" priority="-1" shape="798.40,1000.00 798.40,840.00">
        <lane id="D4D3_0" index="0" speed="13.89" length="144.00" shape="793.60,988.00 793.60,844.00"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="144.00" shape="796.80,988.00 796.80,844.00"/>
    </edge>
    <edge id="D4D3.160.00" from="D4D3.160.00" to="D3" priority="-1" shape="801.60,840.00 801.60,800.00">
        <lane id="D4D3.160.00_0" index="0" speed="13.89" length="24.00" shape="793.60,836.00 793.60,812.00"/>
        <lane id="D4D3.160.00_1" index="1" speed="13.89" length="24.00" shape="796.80,836.00 796.80,812.00"/>
        <lane id="D4D3.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,836.00 800.00,812.00"/>
    </edge>
    <edge id="D4E4" from="D4" to="D4E4.160.00" priority="-1" shape="800.00,998.40 960.00,998.40">
        <lane id="D4E4_0" index="0" speed="13.89" length="144.00" shape="812.00,993.60 956.00,993.60"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="144.00" shape="812.00,996.80 956.00,996.80"/>
    </edge>
    <edge id="D4E4.160.00" from="D4E4.160.00" to="E4" priority="-1" shape="960.00,1001.60 1000.00,1001.60">
        <lane id="D4E4.160.00_0" index="0" speed="13.89" length="24.00" shape="964.00,993.60 988.00,993.60"/>
        <lane id="D4E4.160.00_1" index="1" speed="13.89" length="24.00" shape="964.00,996.80 988.00,996.80"/>
        <lane id="D4E4.160.00_2" index="2" speed="13.89" length="24.00" shape="964.00,1000.00 988.00,1000.00"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1" shape="801.60,1000.00 801.60,1200.00">
        <lane id="D4top3_0" index="0" speed="13.89" length="188.00" shape="806.40,1012.00 806.40,1200.00"/>
        <lane id="D4top3_1" index="1" speed="13.89" length="188.00" shape="803.20,1012.00 803.20,1200.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="E0D0.160.00" priority="-1" shape="1000.00,201.60 840.00,201.60">
        <lane id="E0D0_0" index="0" speed="13.89" length="144.00" shape="988.00,206.40 844.00,206.40"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="144.00" shape="988.00,203.20 844.00,203.20"/>
    </edge>
    <edge id="E0D0.160.00" from="E0D0.160.00" to="D0" priority="-1" shape="840.00,198.40 800.00,198.40">
        <lane id="E0D0.160.00_0" index="0" speed="13.89" length="24.00" shape="836.00,206.40 812.00,206.40"/>
        <lane id="E0D0.160.00_1" index="1" speed="13.89" length="24.00" shape="836.00,203.20 812.00,203.20"/>
        <lane id="E0D0.160.00_2" index="2" speed="13.89" length="24.00" shape="836.00,200.00 812.00,200.00"/>
    </edge>
    <edge id="E0E1" from="E0" to="E0E1.160.00" priority="-1" shape="1001.60,200.00 1001.60,360.00">
        <lane id="E0E1_0" index="0" speed="13.89" length="144.00" shape="1006.40,212.00 1006.40,356.00"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="144.00" shape="1003.20,212.00 1003.20,356.00"/>
    </edge>
    <edge id="E0E1.160.00" from="E0E1.160.00" to="E1" priority="-1" shape="998.40,360.00 998.40,400.00">
        <lane id="E0E1.160.00_0" index="0" speed="13.89" length="24.00" shape="1006.40,364.00 1006.40,388.00"/>
        <lane id="E0E1.160.00_1" index="1" speed="13.89" length="24.00" shape="1003.20,364.00 1003.20,388.00"/>
        <lane id="E0E1.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,364.00 1000.00,388.00"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1" shape="998.40,200.00 998.40,0.00">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="188.00" shape="993.60,188.00 993.60,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="188.00" shape="996.80,188.00 996.80,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1" shape="1000.00,198.40 1200.00,198.40">
        <lane id="E0right0_0" index="0" speed="13.89" length="188.00" shape="1012.00,193.60 1200.00,193.60"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="188.00" shape="1012.00,196.80 1200.00,196.80"/>
    </edge>
    <edge id="E1D1" from="E1" to="E1D1.160.00" priority="-1" shape="1000.00,401.60 840.00,401.60">
        <lane id="E1D1_0" index="0" speed="13.89" length="144.00" shape="988.00,406.40 844.00,406.40"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="144.00" shape="988.00,403.20 844.00,403.20"/>
    </edge>
    <edge id="E1D1.160.00" from="E1D1.160.00" to="D1" priority="-1" shape="840.00,398.40 800.00,398.40">
        <lane id="E1D1.160.00_0" index="0" speed="13.89" length="24.00" shape="836.00,406.40 812.00,406.40"/>
        <lane id="E1D1.160.00_1" index="1" speed="13.89" length="24.00" shape="836.00,403.20 812.00,403.20"/>
        <lane id="E1D1.160.00_2" index="2" speed="13.89" length="24.00" shape="836.00,400.00 812.00,400.00"/>
    </edge>
    <edge id="E1E0" from="E1" to="E1E0.160.00" priority="-1" shape="998.40,400.00 998.40,240.00">
        <lane id="E1E0_0" index="0" speed="13.89" length="144.00" shape="993.60,388.00 993.60,244.00"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="144.00" shape="996.80,388.00 996.80,244.00"/>
    </edge>
    <edge id="E1E0.160.00" from="E1E0.160.00" to="E0" priority="-1" shape="1001.60,240.00 1001.60,200.00">
        <lane id="E1E0.160.00_0" index="0" speed="13.89" length="24.00" shape="993.60,236.00 993.60,212.00"/>
        <lane id="E1E0.160.00_1" index="1" speed="13.89" length="24.00" shape="996.80,236.00 996.80,212.00"/>
        <lane id="E1E0.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,236.00 1000.00,212.00"/>
    </edge>
    <edge id="E1E2" from="E1" to="E1E2.160.00" priority="-1" shape="1001.60,400.00 1001.60,560.00">
        <lane id="E1E2_0" index="0" speed="13.89" length="144.00" shape="1006.40,412.00 1006.40,556.00"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="144.00" shape="1003.20,412.00 1003.20,556.00"/>
    </edge>
    <edge id="E1E2.160.00" from="E1E2.160.00" to="E2" priority="-1" shape="998.40,560.00 998.40,600.00">
        <lane id="E1E2.160.00_0" index="0" speed="13.89" length="24.00" shape="1006.40,564.00 1006.40,588.00"/>
        <lane id="E1E2.160.00_1" index="1" speed="13.89" length="24.00" shape="1003.20,564.00 1003.20,588.00"/>
        <lane id="E1E2.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,564.00 1000.00,588.00"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1" shape="1000.00,398.40 1200.00,398.40">
        <lane id="E1right1_0" index="0" speed="13.89" length="188.00" shape="1012.00,393.60 1200.00,393.60"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="188.00" shape="1012.00,396.80 1200.00,396.80"/>
    </edge>
    <edge id="E2D2" from="E2" to="E2D2.160.00" priority="-1" shape="1000.00,601.60 840.00,601.60">
        <lane id="E2D2_0" index="0" speed="13.89" length="144.00" shape="988.00,606.40 844.00,606.40"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="144.00" shape="988.00,603.20 844.00,603.20"/>
    </edge>
    <edge id="E2D2.160.00" from="E2D2.160.00" to="D2" priority="-1" shape="840.00,598.40 800.00,598.40">
        <lane id="E2D2.160.00_0" index="0" speed="13.89" length="24.00" shape="836.00,606.40 812.00,606.40"/>
        <lane id="E2D2.160.00_1" index="1" speed="13.89" length="24.00" shape="836.00,603.20 812.00,603.20"/>
        <lane id="E2D2.160.00_2" index="2" speed="13.89" length="24.00" shape="836.00,600.00 812.00,600.00"/>
    </edge>
    <edge id="E2E1" from="E2" to="E2E1.160.00" priority="-1" shape="998.40,600.00 998.40,440.00">
        <lane id="E2E1_0" index="0" speed="13.89" length="144.00" shape="993.60,588.00 993.60,444.00"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="144.00" shape="996.80,588.00 996.80,444.00"/>
    </edge>
    <edge id="E2E1.160.00" from="E2E1.160.00" to="E1" priority="-1" shape="1001.60,440.00 1001.60,400.00">
        <lane id="E2E1.160.00_0" index="0" speed="13.89" length="24.00" shape="993.60,436.00 993.60,412.00"/>
        <lane id="E2E1.160.00_1" index="1" speed="13.89" length="24.00" shape="996.80,436.00 996.80,412.00"/>
        <lane id="E2E1.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,436.00 1000.00,412.00"/>
    </edge>
    <edge id="E2E3" from="E2" to="E2E3.160.00" priority="-1" shape="1001.60,600.00 1001.60,760.00">
        <lane id="E2E3_0" index="0" speed="13.89" length="144.00" shape="1006.40,612.00 1006.40,756.00"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="144.00" shape="1003.20,612.00 1003.20,756.00"/>
    </edge>
    <edge id="E2E3.160.00" from="E2E3.160.00" to="E3" priority="-1" shape="998.40,760.00 998.40,800.00">
        <lane id="E2E3.160.00_0" index="0" speed="13.89" length="24.00" shape="1006.40,764.00 1006.40,788.00"/>
        <lane id="E2E3.160.00_1" index="1" speed="13.89" length="24.00" shape="1003.20,764.00 1003.20,788.00"/>
        <lane id="E2E3.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,764.00 1000.00,788.00"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1" shape="1000.00,598.40 1200.00,598.40">
        <lane id="E2right2_0" index="0" speed="13.89" length="188.00" shape="1012.00,593.60 1200.00,593.60"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="188.00" shape="1012.00,596.80 1200.00,596.80"/>
    </edge>
    <edge id="E3D3" from="E3" to="E3D3.160.00" priority="-1" shape="1000.00,801.60 840.00,801.60">
        <lane id="E3D3_0" index="0" speed="13.89" length="144.00" shape="988.00,806.40 844.00,806.40"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="144.00" shape="988.00,803.20 844.00,803.20"/>
    </edge>
    <edge id="E3D3.160.00" from="E3D3.160.00" to="D3" priority="-1" shape="840.00,798.40 800.00,798.40">
        <lane id="E3D3.160.00_0" index="0" speed="13.89" length="24.00" shape="836.00,806.40 812.00,806.40"/>
        <lane id="E3D3.160.00_1" index="1" speed="13.89" length="24.00" shape="836.00,803.20 812.00,803.20"/>
        <lane id="E3D3.160.00_2" index="2" speed="13.89" length="24.00" shape="836.00,800.00 812.00,800.00"/>
    </edge>
    <edge id="E3E2" from="E3" to="E3E2.160.00" priority="-1" shape="998.40,800.00 998.40,640.00">
        <lane id="E3E2_0" index="0" speed="13.89" length="144.00" shape="993.60,788.00 993.60,644.00"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="144.00" shape="996.80,788.00 996.80,644.00"/>
    </edge>
    <edge id="E3E2.160.00" from="E3E2.160.00" to="E2" priority="-1" shape="1001.60,640.00 1001.60,600.00">
        <lane id="E3E2.160.00_0" index="0" speed="13.89" length="24.00" shape="993.60,636.00 993.60,612.00"/>
        <lane id="E3E2.160.00_1" index="1" speed="13.89" length="24.00" shape="996.80,636.00 996.80,612.00"/>
        <lane id="E3E2.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,636.00 1000.00,612.00"/>
    </edge>
    <edge id="E3E4" from="E3" to="E3E4.160.00" priority="-1" shape="1001.60,800.00 1001.60,960.00">
        <lane id="E3E4_0" index="0" speed="13.89" length="144.00" shape="1006.40,812.00 1006.40,956.00"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="144.00" shape="1003.20,812.00 1003.20,956.00"/>
    </edge>
    <edge id="E3E4.160.00" from="E3E4.160.00" to="E4" priority="-1" shape="998.40,960.00 998.40,1000.00">
        <lane id="E3E4.160.00_0" index="0" speed="13.89" length="24.00" shape="1006.40,964.00 1006.40,988.00"/>
        <lane id="E3E4.160.00_1" index="1" speed="13.89" length="24.00" shape="1003.20,964.00 1003.20,988.00"/>
        <lane id="E3E4.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,964.00 1000.00,988.00"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1" shape="1000.00,798.40 1200.00,798.40">
        <lane id="E3right3_0" index="0" speed="13.89" length="188.00" shape="1012.00,793.60 1200.00,793.60"/>
        <lane id="E3right3_1" index="1" speed="13.89" length="188.00" shape="1012.00,796.80 1200.00,796.80"/>
    </edge>
    <edge id="E4D4" from="E4" to="E4D4.160.00" priority="-1" shape="1000.00,1001.60 840.00,1001.60">
        <lane id="E4D4_0" index="0" speed="13.89" length="144.00" shape="988.00,1006.40 844.00,1006.40"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="144.00" shape="988.00,1003.20 844.00,1003.20"/>
    </edge>
    <edge id="E4D4.160.00" from="E4D4.160.00" to="D4" priority="-1" shape="840.00,998.40 800.00,998.40">
        <lane id="E4D4.160.00_0" index="0" speed="13.89" length="24.00" shape="836.00,1006.40 812.00,1006.40"/>
        <lane id="E4D4.160.00_1" index="1" speed="13.89" length="24.00" shape="836.00,1003.20 812.00,1003.20"/>
        <lane id="E4D4.160.00_2" index="2" speed="13.89" length="24.00" shape="836.00,1000.00 812.00,1000.00"/>
    </edge>
    <edge id="E4E3" from="E4" to="E4E3.160.00" priority="-1" shape="998.40,1000.00 998.40,840.00">
        <lane id="E4E3_0" index="0" speed="13.89" length="144.00" shape="993.60,988.00 993.60,844.00"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="144.00" shape="996.80,988.00 996.80,844.00"/>
    </edge>
    <edge id="E4E3.160.00" from="E4E3.160.00" to="E3" priority="-1" shape="1001.60,840.00 1001.60,800.00">
        <lane id="E4E3.160.00_0" index="0" speed="13.89" length="24.00" shape="993.60,836.00 993.60,812.00"/>
        <lane id="E4E3.160.00_1" index="1" speed="13.89" length="24.00" shape="996.80,836.00 996.80,812.00"/>
        <lane id="E4E3.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,836.00 1000.00,812.00"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1" shape="1000.00,998.40 1200.00,998.40">
        <lane id="E4right4_0" index="0" speed="13.89" length="188.00" shape="1012.00,993.60 1200.00,993.60"/>
        <lane id="E4right4_1" index="1" speed="13.89" length="188.00" shape="1012.00,996.80 1200.00,996.80"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1" shape="1001.60,1000.00 1001.60,1200.00">
        <lane id="E4top4_0" index="0" speed="13.89" length="188.00" shape="1006.40,1012.00 1006.40,1200.00"/>
        <lane id="E4top4_1" index="1" speed="13.89" length="188.00" shape="1003.20,1012.00 1003.20,1200.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.160.00" priority="-1" shape="201.60,0.00 201.60,160.00">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="156.00" shape="206.40,-0.00 206.40,156.00"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="156.00" shape="203.20,-0.00 203.20,156.00"/>
    </edge>
    <edge id="bottom0A0.160.00" from="bottom0A0.160.00" to="A0" priority="-1" shape="198.40,160.00 198.40,200.00">
        <lane id="bottom0A0.160.00_0" index="0" speed="13.89" length="24.00" shape="206.40,164.00 206.40,188.00"/>
        <lane id="bottom0A0.160.00_1" index="1" speed="13.89" length="24.00" shape="203.20,164.00 203.20,188.00"/>
        <lane id="bottom0A0.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,164.00 200.00,188.00"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.160.00" priority="-1" shape="401.60,0.00 401.60,160.00">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="156.00" shape="406.40,-0.00 406.40,156.00"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="156.00" shape="403.20,-0.00 403.20,156.00"/>
    </edge>
    <edge id="bottom1B0.160.00" from="bottom1B0.160.00" to="B0" priority="-1" shape="398.40,160.00 398.40,200.00">
        <lane id="bottom1B0.160.00_0" index="0" speed="13.89" length="24.00" shape="406.40,164.00 406.40,188.00"/>
        <lane id="bottom1B0.160.00_1" index="1" speed="13.89" length="24.00" shape="403.20,164.00 403.20,188.00"/>
        <lane id="bottom1B0.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,164.00 400.00,188.00"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="bottom2C0.160.00" priority="-1" shape="601.60,0.00 601.60,160.00">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="156.00" shape="606.40,-0.00 606.40,156.00"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="156.00" shape="603.20,-0.00 603.20,156.00"/>
    </edge>
    <edge id="bottom2C0.160.00" from="bottom2C0.160.00" to="C0" priority="-1" shape="598.40,160.00 598.40,200.00">
        <lane id="bottom2C0.160.00_0" index="0" speed="13.89" length="24.00" shape="606.40,164.00 606.40,188.00"/>
        <lane id="bottom2C0.160.00_1" index="1" speed="13.89" length="24.00" shape="603.20,164.00 603.20,188.00"/>
        <lane id="bottom2C0.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,164.00 600.00,188.00"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="bottom3D0.160.00" priority="-1" shape="801.60,0.00 801.60,160.00">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="156.00" shape="806.40,-0.00 806.40,156.00"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="156.00" shape="803.20,-0.00 803.20,156.00"/>
    </edge>
    <edge id="bottom3D0.160.00" from="bottom3D0.160.00" to="D0" priority="-1" shape="798.40,160.00 798.40,200.00">
        <lane id="bottom3D0.160.00_0" index="0" speed="13.89" length="24.00" shape="806.40,164.00 806.40,188.00"/>
        <lane id="bottom3D0.160.00_1" index="1" speed="13.89" length="24.00" shape="803.20,164.00 803.20,188.00"/>
        <lane id="bottom3D0.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,164.00 800.00,188.00"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="bottom4E0.160.00" priority="-1" shape="1001.60,0.00 1001.60,160.00">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="156.00" shape="1006.40,-0.00 1006.40,156.00"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="156.00" shape="1003.20,-0.00 1003.20,156.00"/>
    </edge>
    <edge id="bottom4E0.160.00" from="bottom4E0.160.00" to="E0" priority="-1" shape="998.40,160.00 998.40,200.00">
        <lane id="bottom4E0.160.00_0" index="0" speed="13.89" length="24.00" shape="1006.40,164.00 1006.40,188.00"/>
        <lane id="bottom4E0.160.00_1" index="1" speed="13.89" length="24.00" shape="1003.20,164.00 1003.20,188.00"/>
        <lane id="bottom4E0.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,164.00 1000.00,188.00"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.160.00" priority="-1" shape="0.00,198.40 160.00,198.40">
        <lane id="left0A0_0" index="0" speed="13.89" length="156.00" shape="-0.00,193.60 156.00,193.60"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="156.00" shape="-0.00,196.80 156.00,196.80"/>
    </edge>
    <edge id="left0A0.160.00" from="left0A0.160.00" to="A0" priority="-1" shape="160.00,201.60 200.00,201.60">
        <lane id="left0A0.160.00_0" index="0" speed="13.89" length="24.00" shape="164.00,193.60 188.00,193.60"/>
        <lane id="left0A0.160.00_1" index="1" speed="13.89" length="24.00" shape="164.00,196.80 188.00,196.80"/>
        <lane id="left0A0.160.00_2" index="2" speed="13.89" length="24.00" shape="164.00,200.00 188.00,200.00"/>
    </edge>
    <edge id="left1A1" from="left1" to="left1A1.160.00" priority="-1" shape="0.00,398.40 160.00,398.40">
        <lane id="left1A1_0" index="0" speed="13.89" length="156.00" shape="-0.00,393.60 156.00,393.60"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="156.00" shape="-0.00,396.80 156.00,396.80"/>
    </edge>
    <edge id="left1A1.160.00" from="left1A1.160.00" to="A1" priority="-1" shape="160.00,401.60 200.00,401.60">
        <lane id="left1A1.160.00_0" index="0" speed="13.89" length="24.00" shape="164.00,393.60 188.00,393.60"/>
        <lane id="left1A1.160.00_1" index="1" speed="13.89" length="24.00" shape="164.00,396.80 188.00,396.80"/>
        <lane id="left1A1.160.00_2" index="2" speed="13.89" length="24.00" shape="164.00,400.00 188.00,400.00"/>
    </edge>
    <edge id="left2A2" from="left2" to="left2A2.160.00" priority="-1" shape="0.00,598.40 160.00,598.40">
        <lane id="left2A2_0" index="0" speed="13.89" length="156.00" shape="-0.00,593.60 156.00,593.60"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="156.00" shape="-0.00,596.80 156.00,596.80"/>
    </edge>
    <edge id="left2A2.160.00" from="left2A2.160.00" to="A2" priority="-1" shape="160.00,601.60 200.00,601.60">
        <lane id="left2A2.160.00_0" index="0" speed="13.89" length="24.00" shape="164.00,593.60 188.00,593.60"/>
        <lane id="left2A2.160.00_1" index="1" speed="13.89" length="24.00" shape="164.00,596.80 188.00,596.80"/>
        <lane id="left2A2.160.00_2" index="2" speed="13.89" length="24.00" shape="164.00,600.00 188.00,600.00"/>
    </edge>
    <edge id="left3A3" from="left3" to="left3A3.160.00" priority="-1" shape="0.00,798.40 160.00,798.40">
        <lane id="left3A3_0" index="0" speed="13.89" length="156.00" shape="-0.00,793.60 156.00,793.60"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="156.00" shape="-0.00,796.80 156.00,796.80"/>
    </edge>
    <edge id="left3A3.160.00" from="left3A3.160.00" to="A3" priority="-1" shape="160.00,801.60 200.00,801.60">
        <lane id="left3A3.160.00_0" index="0" speed="13.89" length="24.00" shape="164.00,793.60 188.00,793.60"/>
        <lane id="left3A3.160.00_1" index="1" speed="13.89" length="24.00" shape="164.00,796.80 188.00,796.80"/>
        <lane id="left3A3.160.00_2" index="2" speed="13.89" length="24.00" shape="164.00,800.00 188.00,800.00"/>
    </edge>
    <edge id="left4A4" from="left4" to="left4A4.160.00" priority="-1" shape="0.00,998.40 160.00,998.40">
        <lane id="left4A4_0" index="0" speed="13.89" length="156.00" shape="-0.00,993.60 156.00,993.60"/>
        <lane id="left4A4_1" index="1" speed="13.89" length="156.00" shape="-0.00,996.80 156.00,996.80"/>
    </edge>
    <edge id="left4A4.160.00" from="left4A4.160.00" to="A4" priority="-1" shape="160.00,1001.60 200.00,1001.60">
        <lane id="left4A4.160.00_0" index="0" speed="13.89" length="24.00" shape="164.00,993.60 188.00,993.60"/>
        <lane id="left4A4.160.00_1" index="1" speed="13.89" length="24.00" shape="164.00,996.80 188.00,996.80"/>
        <lane id="left4A4.160.00_2" index="2" speed="13.89" length="24.00" shape="164.00,1000.00 188.00,1000.00"/>
    </edge>
    <edge id="right0E0" from="right0" to="right0E0.160.00" priority="-1" shape="1200.00,201.60 1040.00,201.60">
        <lane id="right0E0_0" index="0" speed="13.89" length="156.00" shape="1200.00,206.40 1044.00,206.40"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="156.00" shape="1200.00,203.20 1044.00,203.20"/>
    </edge>
    <edge id="right0E0.160.00" from="right0E0.160.00" to="E0" priority="-1" shape="1040.00,198.40 1000.00,198.40">
        <lane id="right0E0.160.00_0" index="0" speed="13.89" length="24.00" shape="1036.00,206.40 1012.00,206.40"/>
        <lane id="right0E0.160.00_1" index="1" speed="13.89" length="24.00" shape="1036.00,203.20 1012.00,203.20"/>
        <lane id="right0E0.160.00_2" index="2" speed="13.89" length="24.00" shape="1036.00,200.00 1012.00,200.00"/>
    </edge>
    <edge id="right1E1" from="right1" to="right1E1.160.00" priority="-1" shape="1200.00,401.60 1040.00,401.60">
        <lane id="right1E1_0" index="0" speed="13.89" length="156.00" shape="1200.00,406.40 1044.00,406.40"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="156.00" shape="1200.00,403.20 1044.00,403.20"/>
    </edge>
    <edge id="right1E1.160.00" from="right1E1.160.00" to="E1" priority="-1" shape="1040.00,398.40 1000.00,398.40">
        <lane id="right1E1.160.00_0" index="0" speed="13.89" length="24.00" shape="1036.00,406.40 1012.00,406.40"/>
        <lane id="right1E1.160.00_1" index="1" speed="13.89" length="24.00" shape="1036.00,403.20 1012.00,403.20"/>
        <lane id="right1E1.160.00_2" index="2" speed="13.89" length="24.00" shape="1036.00,400.00 1012.00,400.00"/>
    </edge>
    <edge id="right2E2" from="right2" to="right2E2.160.00" priority="-1" shape="1200.00,601.60 1040.00,601.60">
        <lane id="right2E2_0" index="0" speed="13.89" length="156.00" shape="1200.00,606.40 1044.00,606.40"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="156.00" shape="1200.00,603.20 1044.00,603.20"/>
    </edge>
    <edge id="right2E2.160.00" from="right2E2.160.00" to="E2" priority="-1" shape="1040.00,598.40 1000.00,598.40">
        <lane id="right2E2.160.00_0" index="0" speed="13.89" length="24.00" shape="1036.00,606.40 1012.00,606.40"/>
        <lane id="right2E2.160.00_1" index="1" speed="13.89" length="24.00" shape="1036.00,603.20 1012.00,603.20"/>
        <lane id="right2E2.160.00_2" index="2" speed="13.89" length="24.00" shape="1036.00,600.00 1012.00,600.00"/>
    </edge>
    <edge id="right3E3" from="right3" to="right3E3.160.00" priority="-1" shape="1200.00,801.60 1040.00,801.60">
        <lane id="right3E3_0" index="0" speed="13.89" length="156.00" shape="1200.00,806.40 1044.00,806.40"/>
        <lane id="right3E3_1" index="1" speed="13.89" length="156.00" shape="1200.00,803.20 1044.00,803.20"/>
    </edge>
    <edge id="right3E3.160.00" from="right3E3.160.00" to="E3" priority="-1" shape="1040.00,798.40 1000.00,798.40">
        <lane id="right3E3.160.00_0" index="0" speed="13.89" length="24.00" shape="1036.00,806.40 1012.00,806.40"/>
        <lane id="right3E3.160.00_1" index="1" speed="13.89" length="24.00" shape="1036.00,803.20 1012.00,803.20"/>
        <lane id="right3E3.160.00_2" index="2" speed="13.89" length="24.00" shape="1036.00,800.00 1012.00,800.00"/>
    </edge>
    <edge id="right4E4" from="right4" to="right4E4.160.00" priority="-1" shape="1200.00,1001.60 1040.00,1001.60">
        <lane id="right4E4_0" index="0" speed="13.89" length="156.00" shape="1200.00,1006.40 1044.00,1006.40"/>
        <lane id="right4E4_1" index="1" speed="13.89" length="156.00" shape="1200.00,1003.20 1044.00,1003.20"/>
    </edge>
    <edge id="right4E4.160.00" from="right4E4.160.00" to="E4" priority="-1" shape="1040.00,998.40 1000.00,998.40">
        <lane id="right4E4.160.00_0" index="0" speed="13.89" length="24.00" shape="1036.00,1006.40 1012.00,1006.40"/>
        <lane id="right4E4.160.00_1" index="1" speed="13.89" length="24.00" shape="1036.00,1003.20 1012.00,1003.20"/>
        <lane id="right4E4.160.00_2" index="2" speed="13.89" length="24.00" shape="1036.00,1000.00 1012.00,1000.00"/>
    </edge>
    <edge id="top0A4" from="top0" to="top0A4.160.00" priority="-1" shape="198.40,1200.00 198.40,1040.00">
        <lane id="top0A4_0" index="0" speed="13.89" length="156.00" shape="193.60,1200.00 193.60,1044.00"/>
        <lane id="top0A4_1" index="1" speed="13.89" length="156.00" shape="196.80,1200.00 196.80,1044.00"/>
    </edge>
    <edge id="top0A4.160.00" from="top0A4.160.00" to="A4" priority="-1" shape="201.60,1040.00 201.60,1000.00">
        <lane id="top0A4.160.00_0" index="0" speed="13.89" length="24.00" shape="193.60,1036.00 193.60,1012.00"/>
        <lane id="top0A4.160.00_1" index="1" speed="13.89" length="24.00" shape="196.80,1036.00 196.80,1012.00"/>
        <lane id="top0A4.160.00_2" index="2" speed="13.89" length="24.00" shape="200.00,1036.00 200.00,1012.00"/>
    </edge>
    <edge id="top1B4" from="top1" to="top1B4.160.00" priority="-1" shape="398.40,1200.00 398.40,1040.00">
        <lane id="top1B4_0" index="0" speed="13.89" length="156.00" shape="393.60,1200.00 393.60,1044.00"/>
        <lane id="top1B4_1" index="1" speed="13.89" length="156.00" shape="396.80,1200.00 396.80,1044.00"/>
    </edge>
    <edge id="top1B4.160.00" from="top1B4.160.00" to="B4" priority="-1" shape="401.60,1040.00 401.60,1000.00">
        <lane id="top1B4.160.00_0" index="0" speed="13.89" length="24.00" shape="393.60,1036.00 393.60,1012.00"/>
        <lane id="top1B4.160.00_1" index="1" speed="13.89" length="24.00" shape="396.80,1036.00 396.80,1012.00"/>
        <lane id="top1B4.160.00_2" index="2" speed="13.89" length="24.00" shape="400.00,1036.00 400.00,1012.00"/>
    </edge>
    <edge id="top2C4" from="top2" to="top2C4.160.00" priority="-1" shape="598.40,1200.00 598.40,1040.00">
        <lane id="top2C4_0" index="0" speed="13.89" length="156.00" shape="593.60,1200.00 593.60,1044.00"/>
        <lane id="top2C4_1" index="1" speed="13.89" length="156.00" shape="596.80,1200.00 596.80,1044.00"/>
    </edge>
    <edge id="top2C4.160.00" from="top2C4.160.00" to="C4" priority="-1" shape="601.60,1040.00 601.60,1000.00">
        <lane id="top2C4.160.00_0" index="0" speed="13.89" length="24.00" shape="593.60,1036.00 593.60,1012.00"/>
        <lane id="top2C4.160.00_1" index="1" speed="13.89" length="24.00" shape="596.80,1036.00 596.80,1012.00"/>
        <lane id="top2C4.160.00_2" index="2" speed="13.89" length="24.00" shape="600.00,1036.00 600.00,1012.00"/>
    </edge>
    <edge id="top3D4" from="top3" to="top3D4.160.00" priority="-1" shape="798.40,1200.00 798.40,1040.00">
        <lane id="top3D4_0" index="0" speed="13.89" length="156.00" shape="793.60,1200.00 793.60,1044.00"/>
        <lane id="top3D4_1" index="1" speed="13.89" length="156.00" shape="796.80,1200.00 796.80,1044.00"/>
    </edge>
    <edge id="top3D4.160.00" from="top3D4.160.00" to="D4" priority="-1" shape="801.60,1040.00 801.60,1000.00">
        <lane id="top3D4.160.00_0" index="0" speed="13.89" length="24.00" shape="793.60,1036.00 793.60,1012.00"/>
        <lane id="top3D4.160.00_1" index="1" speed="13.89" length="24.00" shape="796.80,1036.00 796.80,1012.00"/>
        <lane id="top3D4.160.00_2" index="2" speed="13.89" length="24.00" shape="800.00,1036.00 800.00,1012.00"/>
    </edge>
    <edge id="top4E4" from="top4" to="top4E4.160.00" priority="-1" shape="998.40,1200.00 998.40,1040.00">
        <lane id="top4E4_0" index="0" speed="13.89" length="156.00" shape="993.60,1200.00 993.60,1044.00"/>
        <lane id="top4E4_1" index="1" speed="13.89" length="156.00" shape="996.80,1200.00 996.80,1044.00"/>
    </edge>
    <edge id="top4E4.160.00" from="top4E4.160.00" to="E4" priority="-1" shape="1001.60,1040.00 1001.60,1000.00">
        <lane id="top4E4.160.00_0" index="0" speed="13.89" length="24.00" shape="993.60,1036.00 993.60,1012.00"/>
        <lane id="top4E4.160.00_1" index="1" speed="13.89" length="24.00" shape="996.80,1036.00 996.80,1012.00"/>
        <lane id="top4E4.160.00_2" index="2" speed="13.89" length="24.00" shape="1000.00,1036.00 1000.00,1012.00"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="33" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="200.00" y="200.00" incLanes="A1A0.160.00_0 A1A0.160.00_1 A1A0.160.00_2 B0A0.160.00_0 B0A0.160.00_1 B0A0.160.00_2 bottom0A0.160.00_0 bottom0A0.160.00_1 bottom0A0.160.00_2 left0A0.160.00_0 left0A0.160.00_1 left0A0.160.00_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_20_0 :A0_21_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_22_0 :A0_23_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_24_0 :A0_25_0 :A0_15_0 :A0_16_0 :A0_16_1 :A0_26_0 :A0_27_0" shape="192.00,212.00 208.00,212.00 208.44,209.78 209.00,209.00 209.78,208.44 210.78,208.11 212.00,208.00 212.00,192.00 209.78,191.56 209.00,191.00 208.44,190.22 208.11,189.22 208.00,188.00 192.00,188.00 191.56,190.22 191.00,191.00 190.22,191.56 189.22,191.89 188.00,192.00 188.00,208.00 190.22,208.44 191.00,209.00 191.56,209.78 191.89,210.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A0A1.160.00" type="priority" x="200.00" y="360.00" incLanes="A0A1_0 A0A1_1" intLanes=":A0A1.160.00_0_0 :A0A1.160.00_0_1 :A0A1.160.00_0_2" shape="198.40,364.00 208.00,364.00 208.00,356.00 201.60,356.00 200.77,359.03 199.23,360.97 198.64,362.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A0B0.160.00" type="priority" x="360.00" y="200.00" incLanes="A0B0_0 A0B0_1" intLanes=":A0B0.160.00_0_0 :A0B0.160.00_0_1 :A0B0.160.00_0_2" shape="364.00,201.60 364.00,192.00 356.00,192.00 356.00,198.40 359.03,199.23 360.97,200.77 362.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="200.00" y="400.00" incLanes="A2A1.160.00_0 A2A1.160.00_1 A2A1.160.00_2 B1A1.160.00_0 B1A1.160.00_1 B1A1.160.00_2 A0A1.160.00_0 A0A1.160.00_1 A0A1.160.00_2 left1A1.160.00_0 left1A1.160.00_1 left1A1.160.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_20_0 :A1_21_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_22_0 :A1_23_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_24_0 :A1_25_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_26_0 :A1_27_0" shape="192.00,412.00 208.00,412.00 208.44,409.78 209.00,409.00 209.78,408.44 210.78,408.11 212.00,408.00 212.00,392.00 209.78,391.56 209.00,391.00 208.44,390.22 208.11,389.22 208.00,388.00 192.00,388.00 191.56,390.22 191.00,391.00 190.22,391.56 189.22,391.89 188.00,392.00 188.00,408.00 190.22,408.44 191.00,409.00 191.56,409.78 191.89,410.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A1A0.160.00" type="priority" x="200.00" y="240.00" incLanes="A1A0_0 A1A0_1" intLanes=":A1A0.160.00_0_0 :A1A0.160.00_0_1 :A1A0.160.00_0_2" shape="192.00,244.00 198.40,244.00 199.23,240.97 200.77,239.03 201.36,237.79 201.60,236.00 192.00,236.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1A2.160.00" type="priority" x="200.00" y="560.00" incLanes="A1A2_0 A1A2_1" intLanes=":A1A2.160.00_0_0 :A1A2.160.00_0_1 :A1A2.160.00_0_2" shape="198.40,564.00 208.00,564.00 208.00,556.00 201.60,556.00 200.77,559.03 199.23,560.97 198.64,562.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B1.160.00" type="priority" x="360.00" y="400.00" incLanes="A1B1_0 A1B1_1" intLanes=":A1B1.160.00_0_0 :A1B1.160.00_0_1 :A1B1.160.00_0_2" shape="364.00,401.60 364.00,392.00 356.00,392.00 356.00,398.40 359.03,399.23 360.97,400.77 362.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="200.00" y="600.00" incLanes="A3A2.160.00_0 A3A2.160.00_1 A3A2.160.00_2 B2A2.160.00_0 B2A2.160.00_1 B2A2.160.00_2 A1A2.160.00_0 A1A2.160.00_1 A1A2.160.00_2 left2A2.160.00_0 left2A2.160.00_1 left2A2.160.00_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_20_0 :A2_21_0 :A2_5_0 :A2_6_0 :A2_6_1 :A2_22_0 :A2_23_0 :A2_10_0 :A2_11_0 :A2_11_1 :A2_24_0 :A2_25_0 :A2_15_0 :A2_16_0 :A2_16_1 :A2_26_0 :A2_27_0" shape="192.00,612.00 208.00,612.00 208.44,609.78 209.00,609.00 209.78,608.44 210.78,608.11 212.00,608.00 212.00,592.00 209.78,591.56 209.00,591.00 208.44,590.22 208.11,589.22 208.00,588.00 192.00,588.00 191.56,590.22 191.00,591.00 190.22,591.56 189.22,591.89 188.00,592.00 188.00,608.00 190.22,608.44 191.00,609.00 191.56,609.78 191.89,610.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A2A1.160.00" type="priority" x="200.00" y="440.00" incLanes="A2A1_0 A2A1_1" intLanes=":A2A1.160.00_0_0 :A2A1.160.00_0_1 :A2A1.160.00_0_2" shape="192.00,444.00 198.40,444.00 199.23,440.97 200.77,439.03 201.36,437.79 201.60,436.00 192.00,436.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2A3.160.00" type="priority" x="200.00" y="760.00" incLanes="A2A3_0 A2A3_1" intLanes=":A2A3.160.00_0_0 :A2A3.160.00_0_1 :A2A3.160.00_0_2" shape="198.40,764.00 208.00,764.00 208.00,756.00 201.60,756.00 200.77,759.03 199.23,760.97 198.64,762.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2B2.160.00" type="priority" x="360.00" y="600.00" incLanes="A2B2_0 A2B2_1" intLanes=":A2B2.160.00_0_0 :A2B2.160.00_0_1 :A2B2.160.00_0_2" shape="364.00,601.60 364.00,592.00 356.00,592.00 356.00,598.40 359.03,599.23 360.97,600.77 362.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="200.00" y="800.00" incLanes="A4A3.160.00_0 A4A3.160.00_1 A4A3.160.00_2 B3A3.160.00_0 B3A3.160.00_1 B3A3.160.00_2 A2A3.160.00_0 A2A3.160.00_1 A2A3.160.00_2 left3A3.160.00_0 left3A3.160.00_1 left3A3.160.00_2" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_20_0 :A3_21_0 :A3_5_0 :A3_6_0 :A3_6_1 :A3_22_0 :A3_23_0 :A3_10_0 :A3_11_0 :A3_11_1 :A3_24_0 :A3_25_0 :A3_15_0 :A3_16_0 :A3_16_1 :A3_26_0 :A3_27_0" shape="192.00,812.00 208.00,812.00 208.44,809.78 209.00,809.00 209.78,808.44 210.78,808.11 212.00,808.00 212.00,792.00 209.78,791.56 209.00,791.00 208.44,790.22 208.11,789.22 208.00,788.00 192.00,788.00 191.56,790.22 191.00,791.00 190.22,791.56 189.22,791.89 188.00,792.00 188.00,808.00 190.22,808.44 191.00,809.00 191.56,809.78 191.89,810.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A3A2.160.00" type="priority" x="200.00" y="640.00" incLanes="A3A2_0 A3A2_1" intLanes=":A3A2.160.00_0_0 :A3A2.160.00_0_1 :A3A2.160.00_0_2" shape="192.00,644.00 198.40,644.00 199.23,640.97 200.77,639.03 201.36,637.79 201.60,636.00 192.00,636.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3A4.160.00" type="priority" x="200.00" y="960.00" incLanes="A3A4_0 A3A4_1" intLanes=":A3A4.160.00_0_0 :A3A4.160.00_0_1 :A3A4.160.00_0_2" shape="198.40,964.00 208.00,964.00 208.00,956.00 201.60,956.00 200.77,959.03 199.23,960.97 198.64,962.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3B3.160.00" type="priority" x="360.00" y="800.00" incLanes="A3B3_0 A3B3_1" intLanes=":A3B3.160.00_0_0 :A3B3.160.00_0_1 :A3B3.160.00_0_2" shape="364.00,801.60 364.00,792.00 356.00,792.00 356.00,798.40 359.03,799.23 360.97,800.77 362.21,801.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="200.00" y="1000.00" incLanes="top0A4.160.00_0 top0A4.160.00_1 top0A4.160.00_2 B4A4.160.00_0 B4A4.160.00_1 B4A4.160.00_2 A3A4.160.00_0 A3A4.160.00_1 A3A4.160.00_2 left4A4.160.00_0 left4A4.160.00_1 left4A4.160.00_2" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_20_0 :A4_21_0 :A4_5_0 :A4_6_0 :A4_6_1 :A4_22_0 :A4_23_0 :A4_10_0 :A4_11_0 :A4_11_1 :A4_24_0 :A4_25_0 :A4_15_0 :A4_16_0 :A4_16_1 :A4_26_0 :A4_27_0" shape="192.00,1012.00 208.00,1012.00 208.44,1009.78 209.00,1009.00 209.78,1008.44 210.78,1008.11 212.00,1008.00 212.00,992.00 209.78,991.56 209.00,991.00 208.44,990.22 208.11,989.22 208.00,988.00 192.00,988.00 191.56,990.22 191.00,991.00 190.22,991.56 189.22,991.89 188.00,992.00 188.00,1008.00 190.22,1008.44 191.00,1009.00 191.56,1009.78 191.89,1010.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A4A3.160.00" type="priority" x="200.00" y="840.00" incLanes="A4A3_0 A4A3_1" intLanes=":A4A3.160.00_0_0 :A4A3.160.00_0_1 :A4A3.160.00_0_2" shape="192.00,844.00 198.40,844.00 199.23,840.97 200.77,839.03 201.36,837.79 201.60,836.00 192.00,836.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A4B4.160.00" type="priority" x="360.00" y="1000.00" incLanes="A4B4_0 A4B4_1" intLanes=":A4B4.160.00_0_0 :A4B4.160.00_0_1 :A4B4.160.00_0_2" shape="364.00,1001.60 364.00,992.00 356.00,992.00 356.00,998.40 359.03,999.23 360.97,1000.77 362.21,1001.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="400.00" y="200.00" incLanes="B1B0.160.00_0 B1B0.160.00_1 B1B0.160.00_2 C0B0.160.00_0 C0B0.160.00_1 C0B0.160.00_2 bottom1B0.160.00_0 bottom1B0.160.00_1 bottom1B0.160.00_2 A0B0.160.00_0 A0B0.160.00_1 A0B0.160.00_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_20_0 :B0_21_0 :B0_5_0 :B0_6_0 :B0_6_1 :B0_22_0 :B0_23_0 :B0_10_0 :B0_11_0 :B0_11_1 :B0_24_0 :B0_25_0 :B0_15_0 :B0_16_0 :B0_16_1 :B0_26_0 :B0_27_0" shape="392.00,212.00 408.00,212.00 408.44,209.78 409.00,209.00 409.78,208.44 410.78,208.11 412.00,208.00 412.00,192.00 409.78,191.56 409.00,191.00 408.44,190.22 408.11,189.22 408.00,188.00 392.00,188.00 391.56,190.22 391.00,191.00 390.22,191.56 389.22,191.89 388.00,192.00 388.00,208.00 390.22,208.44 391.00,209.00 391.56,209.78 391.89,210.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B0A0.160.00" type="priority" x="240.00" y="200.00" incLanes="B0A0_0 B0A0_1" intLanes=":B0A0.160.00_0_0 :B0A0.160.00_0_1 :B0A0.160.00_0_2" shape="244.00,208.00 244.00,201.60 240.97,200.77 239.03,199.23 237.79,198.64 236.00,198.40 236.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0B1.160.00" type="priority" x="400.00" y="360.00" incLanes="B0B1_0 B0B1_1" intLanes=":B0B1.160.00_0_0 :B0B1.160.00_0_1 :B0B1.160.00_0_2" shape="398.40,364.00 408.00,364.00 408.00,356.00 401.60,356.00 400.77,359.03 399.23,360.97 398.64,362.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0C0.160.00" type="priority" x="560.00" y="200.00" incLanes="B0C0_0 B0C0_1" intLanes=":B0C0.160.00_0_0 :B0C0.160.00_0_1 :B0C0.160.00_0_2" shape="564.00,201.60 564.00,192.00 556.00,192.00 556.00,198.40 559.03,199.23 560.97,200.77 562.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="400.00" y="400.00" incLanes="B2B1.160.00_0 B2B1.160.00_1 B2B1.160.00_2 C1B1.160.00_0 C1B1.160.00_1 C1B1.160.00_2 B0B1.160.00_0 B0B1.160.00_1 B0B1.160.00_2 A1B1.160.00_0 A1B1.160.00_1 A1B1.160.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_20_0 :B1_21_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_22_0 :B1_23_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_24_0 :B1_25_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_26_0 :B1_27_0" shape="392.00,412.00 408.00,412.00 408.44,409.78 409.00,409.00 409.78,408.44 410.78,408.11 412.00,408.00 412.00,392.00 409.78,391.56 409.00,391.00 408.44,390.22 408.11,389.22 408.00,388.00 392.00,388.00 391.56,390.22 391.00,391.00 390.22,391.56 389.22,391.89 388.00,392.00 388.00,408.00 390.22,408.44 391.00,409.00 391.56,409.78 391.89,410.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B1A1.160.00" type="priority" x="240.00" y="400.00" incLanes="B1A1_0 B1A1_1" intLanes=":B1A1.160.00_0_0 :B1A1.160.00_0_1 :B1A1.160.00_0_2" shape="244.00,408.00 244.00,401.60 240.97,400.77 239.03,399.23 237.79,398.64 236.00,398.40 236.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B0.160.00" type="priority" x="400.00" y="240.00" incLanes="B1B0_0 B1B0_1" intLanes=":B1B0.160.00_0_0 :B1B0.160.00_0_1 :B1B0.160.00_0_2" shape="392.00,244.00 398.40,244.00 399.23,240.97 400.77,239.03 401.36,237.79 401.60,236.00 392.00,236.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B2.160.00" type="priority" x="400.00" y="560.00" incLanes="B1B2_0 B1B2_1" intLanes=":B1B2.160.00_0_0 :B1B2.160.00_0_1 :B1B2.160.00_0_2" shape="398.40,564.00 408.00,564.00 408.00,556.00 401.60,556.00 400.77,559.03 399.23,560.97 398.64,562.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.160.00" type="priority" x="560.00" y="400.00" incLanes="B1C1_0 B1C1_1" intLanes=":B1C1.160.00_0_0 :B1C1.160.00_0_1 :B1C1.160.00_0_2" shape="564.00,401.60 564.00,392.00 556.00,392.00 556.00,398.40 559.03,399.23 560.97,400.77 562.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="400.00" y="600.00" incLanes="B3B2.160.00_0 B3B2.160.00_1 B3B2.160.00_2 C2B2.160.00_0 C2B2.160.00_1 C2B2.160.00_2 B1B2.160.00_0 B1B2.160.00_1 B1B2.160.00_2 A2B2.160.00_0 A2B2.160.00_1 A2B2.160.00_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_20_0 :B2_21_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_22_0 :B2_23_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_24_0 :B2_25_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_26_0 :B2_27_0" shape="392.00,612.00 408.00,612.00 408.44,609.78 409.00,609.00 409.78,608.44 410.78,608.11 412.00,608.00 412.00,592.00 409.78,591.56 409.00,591.00 408.44,590.22 408.11,589.22 408.00,588.00 392.00,588.00 391.56,590.22 391.00,591.00 390.22,591.56 389.22,591.89 388.00,592.00 388.00,608.00 390.22,608.44 391.00,609.00 391.56,609.78 391.89,610.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B2A2.160.00" type="priority" x="240.00" y="600.00" incLanes="B2A2_0 B2A2_1" intLanes=":B2A2.160.00_0_0 :B2A2.160.00_0_1 :B2A2.160.00_0_2" shape="244.00,608.00 244.00,601.60 240.97,600.77 239.03,599.23 237.79,598.64 236.00,598.40 236.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B1.160.00" type="priority" x="400.00" y="440.00" incLanes="B2B1_0 B2B1_1" intLanes=":B2B1.160.00_0_0 :B2B1.160.00_0_1 :B2B1.160.00_0_2" shape="392.00,444.00 398.40,444.00 399.23,440.97 400.77,439.03 401.36,437.79 401.60,436.00 392.00,436.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B3.160.00" type="priority" x="400.00" y="760.00" incLanes="B2B3_0 B2B3_1" intLanes=":B2B3.160.00_0_0 :B2B3.160.00_0_1 :B2B3.160.00_0_2" shape="398.40,764.00 408.00,764.00 408.00,756.00 401.60,756.00 400.77,759.03 399.23,760.97 398.64,762.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2C2.160.00" type="priority" x="560.00" y="600.00" incLanes="B2C2_0 B2C2_1" intLanes=":B2C2.160.00_0_0 :B2C2.160.00_0_1 :B2C2.160.00_0_2" shape="564.00,601.60 564.00,592.00 556.00,592.00 556.00,598.40 559.03,599.23 560.97,600.77 562.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="400.00" y="800.00" incLanes="B4B3.160.00_0 B4B3.160.00_1 B4B3.160.00_2 C3B3.160.00_0 C3B3.160.00_1 C3B3.160.00_2 B2B3.160.00_0 B2B3.160.00_1 B2B3.160.00_2 A3B3.160.00_0 A3B3.160.00_1 A3B3.160.00_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_20_0 :B3_21_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_22_0 :B3_23_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_24_0 :B3_25_0 :B3_15_0 :B3_16_0 :B3_16_1 :B3_26_0 :B3_27_0" shape="392.00,812.00 408.00,812.00 408.44,809.78 409.00,809.00 409.78,808.44 410.78,808.11 412.00,808.00 412.00,792.00 409.78,791.56 409.00,791.00 408.44,790.22 408.11,789.22 408.00,788.00 392.00,788.00 391.56,790.22 391.00,791.00 390.22,791.56 389.22,791.89 388.00,792.00 388.00,808.00 390.22,808.44 391.00,809.00 391.56,809.78 391.89,810.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B3A3.160.00" type="priority" x="240.00" y="800.00" incLanes="B3A3_0 B3A3_1" intLanes=":B3A3.160.00_0_0 :B3A3.160.00_0_1 :B3A3.160.00_0_2" shape="244.00,808.00 244.00,801.60 240.97,800.77 239.03,799.23 237.79,798.64 236.00,798.40 236.00,808.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3B2.160.00" type="priority" x="400.00" y="640.00" incLanes="B3B2_0 B3B2_1" intLanes=":B3B2.160.00_0_0 :B3B2.160.00_0_1 :B3B2.160.00_0_2" shape="392.00,644.00 398.40,644.00 399.23,640.97 400.77,639.03 401.36,637.79 401.60,636.00 392.00,636.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3B4.160.00" type="priority" x="400.00" y="960.00" incLanes="B3B4_0 B3B4_1" intLanes=":B3B4.160.00_0_0 :B3B4.160.00_0_1 :B3B4.160.00_0_2" shape="398.40,964.00 408.00,964.00 408.00,956.00 401.60,956.00 400.77,959.03 399.23,960.97 398.64,962.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3C3.160.00" type="priority" x="560.00" y="800.00" incLanes="B3C3_0 B3C3_1" intLanes=":B3C3.160.00_0_0 :B3C3.160.00_0_1 :B3C3.160.00_0_2" shape="564.00,801.60 564.00,792.00 556.00,792.00 556.00,798.40 559.03,799.23 560.97,800.77 562.21,801.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="400.00" y="1000.00" incLanes="top1B4.160.00_0 top1B4.160.00_1 top1B4.160.00_2 C4B4.160.00_0 C4B4.160.00_1 C4B4.160.00_2 B3B4.160.00_0 B3B4.160.00_1 B3B4.160.00_2 A4B4.160.00_0 A4B4.160.00_1 A4B4.160.00_2" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_20_0 :B4_21_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_22_0 :B4_23_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_24_0 :B4_25_0 :B4_15_0 :B4_16_0 :B4_16_1 :B4_26_0 :B4_27_0" shape="392.00,1012.00 408.00,1012.00 408.44,1009.78 409.00,1009.00 409.78,1008.44 410.78,1008.11 412.00,1008.00 412.00,992.00 409.78,991.56 409.00,991.00 408.44,990.22 408.11,989.22 408.00,988.00 392.00,988.00 391.56,990.22 391.00,991.00 390.22,991.56 389.22,991.89 388.00,992.00 388.00,1008.00 390.22,1008.44 391.00,1009.00 391.56,1009.78 391.89,1010.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B4A4.160.00" type="priority" x="240.00" y="1000.00" incLanes="B4A4_0 B4A4_1" intLanes=":B4A4.160.00_0_0 :B4A4.160.00_0_1 :B4A4.160.00_0_2" shape="244.00,1008.00 244.00,1001.60 240.97,1000.77 239.03,999.23 237.79,998.64 236.00,998.40 236.00,1008.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4B3.160.00" type="priority" x="400.00" y="840.00" incLanes="B4B3_0 B4B3_1" intLanes=":B4B3.160.00_0_0 :B4B3.160.00_0_1 :B4B3.160.00_0_2" shape="392.00,844.00 398.40,844.00 399.23,840.97 400.77,839.03 401.36,837.79 401.60,836.00 392.00,836.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4C4.160.00" type="priority" x="560.00" y="1000.00" incLanes="B4C4_0 B4C4_1" intLanes=":B4C4.160.00_0_0 :B4C4.160.00_0_1 :B4C4.160.00_0_2" shape="564.00,1001.60 564.00,992.00 556.00,992.00 556.00,998.40 559.03,999.23 560.97,1000.77 562.21,1001.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="600.00" y="200.00" incLanes="C1C0.160.00_0 C1C0.160.00_1 C1C0.160.00_2 D0C0.160.00_0 D0C0.160.00_1 D0C0.160.00_2 bottom2C0.160.00_0 bottom2C0.160.00_1 bottom2C0.160.00_2 B0C0.160.00_0 B0C0.160.00_1 B0C0.160.00_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_20_0 :C0_21_0 :C0_5_0 :C0_6_0 :C0_6_1 :C0_22_0 :C0_23_0 :C0_10_0 :C0_11_0 :C0_11_1 :C0_24_0 :C0_25_0 :C0_15_0 :C0_16_0 :C0_16_1 :C0_26_0 :C0_27_0" shape="592.00,212.00 608.00,212.00 608.44,209.78 609.00,209.00 609.78,208.44 610.78,208.11 612.00,208.00 612.00,192.00 609.78,191.56 609.00,191.00 608.44,190.22 608.11,189.22 608.00,188.00 592.00,188.00 591.56,190.22 591.00,191.00 590.22,191.56 589.22,191.89 588.00,192.00 588.00,208.00 590.22,208.44 591.00,209.00 591.56,209.78 591.89,210.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C0B0.160.00" type="priority" x="440.00" y="200.00" incLanes="C0B0_0 C0B0_1" intLanes=":C0B0.160.00_0_0 :C0B0.160.00_0_1 :C0B0.160.00_0_2" shape="444.00,208.00 444.00,201.60 440.97,200.77 439.03,199.23 437.79,198.64 436.00,198.40 436.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0C1.160.00" type="priority" x="600.00" y="360.00" incLanes="C0C1_0 C0C1_1" intLanes=":C0C1.160.00_0_0 :C0C1.160.00_0_1 :C0C1.160.00_0_2" shape="598.40,364.00 608.00,364.00 608.00,356.00 601.60,356.00 600.77,359.03 599.23,360.97 598.64,362.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0D0.160.00" type="priority" x="760.00" y="200.00" incLanes="C0D0_0 C0D0_1" intLanes=":C0D0.160.00_0_0 :C0D0.160.00_0_1 :C0D0.160.00_0_2" shape="764.00,201.60 764.00,192.00 756.00,192.00 756.00,198.40 759.03,199.23 760.97,200.77 762.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="600.00" y="400.00" incLanes="C2C1.160.00_0 C2C1.160.00_1 C2C1.160.00_2 D1C1.160.00_0 D1C1.160.00_1 D1C1.160.00_2 C0C1.160.00_0 C0C1.160.00_1 C0C1.160.00_2 B1C1.160.00_0 B1C1.160.00_1 B1C1.160.00_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_20_0 :C1_21_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_22_0 :C1_23_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_24_0 :C1_25_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_26_0 :C1_27_0" shape="592.00,412.00 608.00,412.00 608.44,409.78 609.00,409.00 609.78,408.44 610.78,408.11 612.00,408.00 612.00,392.00 609.78,391.56 609.00,391.00 608.44,390.22 608.11,389.22 608.00,388.00 592.00,388.00 591.56,390.22 591.00,391.00 590.22,391.56 589.22,391.89 588.00,392.00 588.00,408.00 590.22,408.44 591.00,409.00 591.56,409.78 591.89,410.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C1B1.160.00" type="priority" x="440.00" y="400.00" incLanes="C1B1_0 C1B1_1" intLanes=":C1B1.160.00_0_0 :C1B1.160.00_0_1 :C1B1.160.00_0_2" shape="444.00,408.00 444.00,401.60 440.97,400.77 439.03,399.23 437.79,398.64 436.00,398.40 436.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C0.160.00" type="priority" x="600.00" y="240.00" incLanes="C1C0_0 C1C0_1" intLanes=":C1C0.160.00_0_0 :C1C0.160.00_0_1 :C1C0.160.00_0_2" shape="592.00,244.00 598.40,244.00 599.23,240.97 600.77,239.03 601.36,237.79 601.60,236.00 592.00,236.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C2.160.00" type="priority" x="600.00" y="560.00" incLanes="C1C2_0 C1C2_1" intLanes=":C1C2.160.00_0_0 :C1C2.160.00_0_1 :C1C2.160.00_0_2" shape="598.40,564.00 608.00,564.00 608.00,556.00 601.60,556.00 600.77,559.03 599.23,560.97 598.64,562.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1D1.160.00" type="priority" x="760.00" y="400.00" incLanes="C1D1_0 C1D1_1" intLanes=":C1D1.160.00_0_0 :C1D1.160.00_0_1 :C1D1.160.00_0_2" shape="764.00,401.60 764.00,392.00 756.00,392.00 756.00,398.40 759.03,399.23 760.97,400.77 762.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="600.00" y="600.00" incLanes="C3C2.160.00_0 C3C2.160.00_1 C3C2.160.00_2 D2C2.160.00_0 D2C2.160.00_1 D2C2.160.00_2 C1C2.160.00_0 C1C2.160.00_1 C1C2.160.00_2 B2C2.160.00_0 B2C2.160.00_1 B2C2.160.00_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_20_0 :C2_21_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_22_0 :C2_23_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_24_0 :C2_25_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_26_0 :C2_27_0" shape="592.00,612.00 608.00,612.00 608.44,609.78 609.00,609.00 609.78,608.44 610.78,608.11 612.00,608.00 612.00,592.00 609.78,591.56 609.00,591.00 608.44,590.22 608.11,589.22 608.00,588.00 592.00,588.00 591.56,590.22 591.00,591.00 590.22,591.56 589.22,591.89 588.00,592.00 588.00,608.00 590.22,608.44 591.00,609.00 591.56,609.78 591.89,610.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C2B2.160.00" type="priority" x="440.00" y="600.00" incLanes="C2B2_0 C2B2_1" intLanes=":C2B2.160.00_0_0 :C2B2.160.00_0_1 :C2B2.160.00_0_2" shape="444.00,608.00 444.00,601.60 440.97,600.77 439.03,599.23 437.79,598.64 436.00,598.40 436.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C1.160.00" type="priority" x="600.00" y="440.00" incLanes="C2C1_0 C2C1_1" intLanes=":C2C1.160.00_0_0 :C2C1.160.00_0_1 :C2C1.160.00_0_2" shape="592.00,444.00 598.40,444.00 599.23,440.97 600.77,439.03 601.36,437.79 601.60,436.00 592.00,436.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C3.160.00" type="priority" x="600.00" y="760.00" incLanes="C2C3_0 C2C3_1" intLanes=":C2C3.160.00_0_0 :C2C3.160.00_0_1 :C2C3.160.00_0_2" shape="598.40,764.00 608.00,764.00 608.00,756.00 601.60,756.00 600.77,759.03 599.23,760.97 598.64,762.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2D2.160.00" type="priority" x="760.00" y="600.00" incLanes="C2D2_0 C2D2_1" intLanes=":C2D2.160.00_0_0 :C2D2.160.00_0_1 :C2D2.160.00_0_2" shape="764.00,601.60 764.00,592.00 756.00,592.00 756.00,598.40 759.03,599.23 760.97,600.77 762.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="600.00" y="800.00" incLanes="C4C3.160.00_0 C4C3.160.00_1 C4C3.160.00_2 D3C3.160.00_0 D3C3.160.00_1 D3C3.160.00_2 C2C3.160.00_0 C2C3.160.00_1 C2C3.160.00_2 B3C3.160.00_0 B3C3.160.00_1 B3C3.160.00_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_20_0 :C3_21_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_22_0 :C3_23_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_24_0 :C3_25_0 :C3_15_0 :C3_16_0 :C3_16_1 :C3_26_0 :C3_27_0" shape="592.00,812.00 608.00,812.00 608.44,809.78 609.00,809.00 609.78,808.44 610.78,808.11 612.00,808.00 612.00,792.00 609.78,791.56 609.00,791.00 608.44,790.22 608.11,789.22 608.00,788.00 592.00,788.00 591.56,790.22 591.00,791.00 590.22,791.56 589.22,791.89 588.00,792.00 588.00,808.00 590.22,808.44 591.00,809.00 591.56,809.78 591.89,810.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C3B3.160.00" type="priority" x="440.00" y="800.00" incLanes="C3B3_0 C3B3_1" intLanes=":C3B3.160.00_0_0 :C3B3.160.00_0_1 :C3B3.160.00_0_2" shape="444.00,808.00 444.00,801.60 440.97,800.77 439.03,799.23 437.79,798.64 436.00,798.40 436.00,808.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C2.160.00" type="priority" x="600.00" y="640.00" incLanes="C3C2_0 C3C2_1" intLanes=":C3C2.160.00_0_0 :C3C2.160.00_0_1 :C3C2.160.00_0_2" shape="592.00,644.00 598.40,644.00 599.23,640.97 600.77,639.03 601.36,637.79 601.60,636.00 592.00,636.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C4.160.00" type="priority" x="600.00" y="960.00" incLanes="C3C4_0 C3C4_1" intLanes=":C3C4.160.00_0_0 :C3C4.160.00_0_1 :C3C4.160.00_0_2" shape="598.40,964.00 608.00,964.00 608.00,956.00 601.60,956.00 600.77,959.03 599.23,960.97 598.64,962.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3D3.160.00" type="priority" x="760.00" y="800.00" incLanes="C3D3_0 C3D3_1" intLanes=":C3D3.160.00_0_0 :C3D3.160.00_0_1 :C3D3.160.00_0_2" shape="764.00,801.60 764.00,792.00 756.00,792.00 756.00,798.40 759.03,799.23 760.97,800.77 762.21,801.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="600.00" y="1000.00" incLanes="top2C4.160.00_0 top2C4.160.00_1 top2C4.160.00_2 D4C4.160.00_0 D4C4.160.00_1 D4C4.160.00_2 C3C4.160.00_0 C3C4.160.00_1 C3C4.160.00_2 B4C4.160.00_0 B4C4.160.00_1 B4C4.160.00_2" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_20_0 :C4_21_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_22_0 :C4_23_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_24_0 :C4_25_0 :C4_15_0 :C4_16_0 :C4_16_1 :C4_26_0 :C4_27_0" shape="592.00,1012.00 608.00,1012.00 608.44,1009.78 609.00,1009.00 609.78,1008.44 610.78,1008.11 612.00,1008.00 612.00,992.00 609.78,991.56 609.00,991.00 608.44,990.22 608.11,989.22 608.00,988.00 592.00,988.00 591.56,990.22 591.00,991.00 590.22,991.56 589.22,991.89 588.00,992.00 588.00,1008.00 590.22,1008.44 591.00,1009.00 591.56,1009.78 591.89,1010.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C4B4.160.00" type="priority" x="440.00" y="1000.00" incLanes="C4B4_0 C4B4_1" intLanes=":C4B4.160.00_0_0 :C4B4.160.00_0_1 :C4B4.160.00_0_2" shape="444.00,1008.00 444.00,1001.60 440.97,1000.77 439.03,999.23 437.79,998.64 436.00,998.40 436.00,1008.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4C3.160.00" type="priority" x="600.00" y="840.00" incLanes="C4C3_0 C4C3_1" intLanes=":C4C3.160.00_0_0 :C4C3.160.00_0_1 :C4C3.160.00_0_2" shape="592.00,844.00 598.40,844.00 599.23,840.97 600.77,839.03 601.36,837.79 601.60,836.00 592.00,836.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4D4.160.00" type="priority" x="760.00" y="1000.00" incLanes="C4D4_0 C4D4_1" intLanes=":C4D4.160.00_0_0 :C4D4.160.00_0_1 :C4D4.160.00_0_2" shape="764.00,1001.60 764.00,992.00 756.00,992.00 756.00,998.40 759.03,999.23 760.97,1000.77 762.21,1001.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="800.00" y="200.00" incLanes="D1D0.160.00_0 D1D0.160.00_1 D1D0.160.00_2 E0D0.160.00_0 E0D0.160.00_1 E0D0.160.00_2 bottom3D0.160.00_0 bottom3D0.160.00_1 bottom3D0.160.00_2 C0D0.160.00_0 C0D0.160.00_1 C0D0.160.00_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_20_0 :D0_21_0 :D0_5_0 :D0_6_0 :D0_6_1 :D0_22_0 :D0_23_0 :D0_10_0 :D0_11_0 :D0_11_1 :D0_24_0 :D0_25_0 :D0_15_0 :D0_16_0 :D0_16_1 :D0_26_0 :D0_27_0" shape="792.00,212.00 808.00,212.00 808.44,209.78 809.00,209.00 809.78,208.44 810.78,208.11 812.00,208.00 812.00,192.00 809.78,191.56 809.00,191.00 808.44,190.22 808.11,189.22 808.00,188.00 792.00,188.00 791.56,190.22 791.00,191.00 790.22,191.56 789.22,191.89 788.00,192.00 788.00,208.00 790.22,208.44 791.00,209.00 791.56,209.78 791.89,210.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D0C0.160.00" type="priority" x="640.00" y="200.00" incLanes="D0C0_0 D0C0_1" intLanes=":D0C0.160.00_0_0 :D0C0.160.00_0_1 :D0C0.160.00_0_2" shape="644.00,208.00 644.00,201.60 640.97,200.77 639.03,199.23 637.79,198.64 636.00,198.40 636.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0D1.160.00" type="priority" x="800.00" y="360.00" incLanes="D0D1_0 D0D1_1" intLanes=":D0D1.160.00_0_0 :D0D1.160.00_0_1 :D0D1.160.00_0_2" shape="798.40,364.00 808.00,364.00 808.00,356.00 801.60,356.00 800.77,359.03 799.23,360.97 798.64,362.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0E0.160.00" type="priority" x="960.00" y="200.00" incLanes="D0E0_0 D0E0_1" intLanes=":D0E0.160.00_0_0 :D0E0.160.00_0_1 :D0E0.160.00_0_2" shape="964.00,201.60 964.00,192.00 956.00,192.00 956.00,198.40 959.03,199.23 960.97,200.77 962.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="800.00" y="400.00" incLanes="D2D1.160.00_0 D2D1.160.00_1 D2D1.160.00_2 E1D1.160.00_0 E1D1.160.00_1 E1D1.160.00_2 D0D1.160.00_0 D0D1.160.00_1 D0D1.160.00_2 C1D1.160.00_0 C1D1.160.00_1 C1D1.160.00_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_20_0 :D1_21_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_22_0 :D1_23_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_24_0 :D1_25_0 :D1_15_0 :D1_16_0 :D1_16_1 :D1_26_0 :D1_27_0" shape="792.00,412.00 808.00,412.00 808.44,409.78 809.00,409.00 809.78,408.44 810.78,408.11 812.00,408.00 812.00,392.00 809.78,391.56 809.00,391.00 808.44,390.22 808.11,389.22 808.00,388.00 792.00,388.00 791.56,390.22 791.00,391.00 790.22,391.56 789.22,391.89 788.00,392.00 788.00,408.00 790.22,408.44 791.00,409.00 791.56,409.78 791.89,410.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D1C1.160.00" type="priority" x="640.00" y="400.00" incLanes="D1C1_0 D1C1_1" intLanes=":D1C1.160.00_0_0 :D1C1.160.00_0_1 :D1C1.160.00_0_2" shape="644.00,408.00 644.00,401.60 640.97,400.77 639.03,399.23 637.79,398.64 636.00,398.40 636.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D0.160.00" type="priority" x="800.00" y="240.00" incLanes="D1D0_0 D1D0_1" intLanes=":D1D0.160.00_0_0 :D1D0.160.00_0_1 :D1D0.160.00_0_2" shape="792.00,244.00 798.40,244.00 799.23,240.97 800.77,239.03 801.36,237.79 801.60,236.00 792.00,236.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D2.160.00" type="priority" x="800.00" y="560.00" incLanes="D1D2_0 D1D2_1" intLanes=":D1D2.160.00_0_0 :D1D2.160.00_0_1 :D1D2.160.00_0_2" shape="798.40,564.00 808.00,564.00 808.00,556.00 801.60,556.00 800.77,559.03 799.23,560.97 798.64,562.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1E1.160.00" type="priority" x="960.00" y="400.00" incLanes="D1E1_0 D1E1_1" intLanes=":D1E1.160.00_0_0 :D1E1.160.00_0_1 :D1E1.160.00_0_2" shape="964.00,401.60 964.00,392.00 956.00,392.00 956.00,398.40 959.03,399.23 960.97,400.77 962.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="800.00" y="600.00" incLanes="D3D2.160.00_0 D3D2.160.00_1 D3D2.160.00_2 E2D2.160.00_0 E2D2.160.00_1 E2D2.160.00_2 D1D2.160.00_0 D1D2.160.00_1 D1D2.160.00_2 C2D2.160.00_0 C2D2.160.00_1 C2D2.160.00_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_20_0 :D2_21_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_22_0 :D2_23_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_24_0 :D2_25_0 :D2_15_0 :D2_16_0 :D2_16_1 :D2_26_0 :D2_27_0" shape="792.00,612.00 808.00,612.00 808.44,609.78 809.00,609.00 809.78,608.44 810.78,608.11 812.00,608.00 812.00,592.00 809.78,591.56 809.00,591.00 808.44,590.22 808.11,589.22 808.00,588.00 792.00,588.00 791.56,590.22 791.00,591.00 790.22,591.56 789.22,591.89 788.00,592.00 788.00,608.00 790.22,608.44 791.00,609.00 791.56,609.78 791.89,610.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D2C2.160.00" type="priority" x="640.00" y="600.00" incLanes="D2C2_0 D2C2_1" intLanes=":D2C2.160.00_0_0 :D2C2.160.00_0_1 :D2C2.160.00_0_2" shape="644.00,608.00 644.00,601.60 640.97,600.77 639.03,599.23 637.79,598.64 636.00,598.40 636.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2D1.160.00" type="priority" x="800.00" y="440.00" incLanes="D2D1_0 D2D1_1" intLanes=":D2D1.160.00_0_0 :D2D1.160.00_0_1 :D2D1.160.00_0_2" shape="792.00,444.00 798.40,444.00 799.23,440.97 800.77,439.03 801.36,437.79 801.60,436.00 792.00,436.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2D3.160.00" type="priority" x="800.00" y="760.00" incLanes="D2D3_0 D2D3_1" intLanes=":D2D3.160.00_0_0 :D2D3.160.00_0_1 :D2D3.160.00_0_2" shape="798.40,764.00 808.00,764.00 808.00,756.00 801.60,756.00 800.77,759.03 799.23,760.97 798.64,762.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2E2.160.00" type="priority" x="960.00" y="600.00" incLanes="D2E2_0 D2E2_1" intLanes=":D2E2.160.00_0_0 :D2E2.160.00_0_1 :D2E2.160.00_0_2" shape="964.00,601.60 964.00,592.00 956.00,592.00 956.00,598.40 959.03,599.23 960.97,600.77 962.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="800.00" y="800.00" incLanes="D4D3.160.00_0 D4D3.160.00_1 D4D3.160.00_2 E3D3.160.00_0 E3D3.160.00_1 E3D3.160.00_2 D2D3.160.00_0 D2D3.160.00_1 D2D3.160.00_2 C3D3.160.00_0 C3D3.160.00_1 C3D3.160.00_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_20_0 :D3_21_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_22_0 :D3_23_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_24_0 :D3_25_0 :D3_15_0 :D3_16_0 :D3_16_1 :D3_26_0 :D3_27_0" shape="792.00,812.00 808.00,812.00 808.44,809.78 809.00,809.00 809.78,808.44 810.78,808.11 812.00,808.00 812.00,792.00 809.78,791.56 809.00,791.00 808.44,790.22 808.11,789.22 808.00,788.00 792.00,788.00 791.56,790.22 791.00,791.00 790.22,791.56 789.22,791.89 788.00,792.00 788.00,808.00 790.22,808.44 791.00,809.00 791.56,809.78 791.89,810.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D3C3.160.00" type="priority" x="640.00" y="800.00" incLanes="D3C3_0 D3C3_1" intLanes=":D3C3.160.00_0_0 :D3C3.160.00_0_1 :D3C3.160.00_0_2" shape="644.00,808.00 644.00,801.60 640.97,800.77 639.03,799.23 637.79,798.64 636.00,798.40 636.00,808.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3D2.160.00" type="priority" x="800.00" y="640.00" incLanes="D3D2_0 D3D2_1" intLanes=":D3D2.160.00_0_0 :D3D2.160.00_0_1 :D3D2.160.00_0_2" shape="792.00,644.00 798.40,644.00 799.23,640.97 800.77,639.03 801.36,637.79 801.60,636.00 792.00,636.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3D4.160.00" type="priority" x="800.00" y="960.00" incLanes="D3D4_0 D3D4_1" intLanes=":D3D4.160.00_0_0 :D3D4.160.00_0_1 :D3D4.160.00_0_2" shape="798.40,964.00 808.00,964.00 808.00,956.00 801.60,956.00 800.77,959.03 799.23,960.97 798.64,962.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3E3.160.00" type="priority" x="960.00" y="800.00" incLanes="D3E3_0 D3E3_1" intLanes=":D3E3.160.00_0_0 :D3E3.160.00_0_1 :D3E3.160.00_0_2" shape="964.00,801.60 964.00,792.00 956.00,792.00 956.00,798.40 959.03,799.23 960.97,800.77 962.21,801.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="800.00" y="1000.00" incLanes="top3D4.160.00_0 top3D4.160.00_1 top3D4.160.00_2 E4D4.160.00_0 E4D4.160.00_1 E4D4.160.00_2 D3D4.160.00_0 D3D4.160.00_1 D3D4.160.00_2 C4D4.160.00_0 C4D4.160.00_1 C4D4.160.00_2" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_20_0 :D4_21_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_22_0 :D4_23_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_24_0 :D4_25_0 :D4_15_0 :D4_16_0 :D4_16_1 :D4_26_0 :D4_27_0" shape="792.00,1012.00 808.00,1012.00 808.44,1009.78 809.00,1009.00 809.78,1008.44 810.78,1008.11 812.00,1008.00 812.00,992.00 809.78,991.56 809.00,991.00 808.44,990.22 808.11,989.22 808.00,988.00 792.00,988.00 791.56,990.22 791.00,991.00 790.22,991.56 789.22,991.89 788.00,992.00 788.00,1008.00 790.22,1008.44 791.00,1009.00 791.56,1009.78 791.89,1010.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D4C4.160.00" type="priority" x="640.00" y="1000.00" incLanes="D4C4_0 D4C4_1" intLanes=":D4C4.160.00_0_0 :D4C4.160.00_0_1 :D4C4.160.00_0_2" shape="644.00,1008.00 644.00,1001.60 640.97,1000.77 639.03,999.23 637.79,998.64 636.00,998.40 636.00,1008.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D4D3.160.00" type="priority" x="800.00" y="840.00" incLanes="D4D3_0 D4D3_1" intLanes=":D4D3.160.00_0_0 :D4D3.160.00_0_1 :D4D3.160.00_0_2" shape="792.00,844.00 798.40,844.00 799.23,840.97 800.77,839.03 801.36,837.79 801.60,836.00 792.00,836.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D4E4.160.00" type="priority" x="960.00" y="1000.00" incLanes="D4E4_0 D4E4_1" intLanes=":D4E4.160.00_0_0 :D4E4.160.00_0_1 :D4E4.160.00_0_2" shape="964.00,1001.60 964.00,992.00 956.00,992.00 956.00,998.40 959.03,999.23 960.97,1000.77 962.21,1001.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1000.00" y="200.00" incLanes="E1E0.160.00_0 E1E0.160.00_1 E1E0.160.00_2 right0E0.160.00_0 right0E0.160.00_1 right0E0.160.00_2 bottom4E0.160.00_0 bottom4E0.160.00_1 bottom4E0.160.00_2 D0E0.160.00_0 D0E0.160.00_1 D0E0.160.00_2" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_20_0 :E0_21_0 :E0_5_0 :E0_6_0 :E0_6_1 :E0_22_0 :E0_23_0 :E0_10_0 :E0_11_0 :E0_11_1 :E0_24_0 :E0_25_0 :E0_15_0 :E0_16_0 :E0_16_1 :E0_26_0 :E0_27_0" shape="992.00,212.00 1008.00,212.00 1008.44,209.78 1009.00,209.00 1009.78,208.44 1010.78,208.11 1012.00,208.00 1012.00,192.00 1009.78,191.56 1009.00,191.00 1008.44,190.22 1008.11,189.22 1008.00,188.00 992.00,188.00 991.56,190.22 991.00,191.00 990.22,191.56 989.22,191.89 988.00,192.00 988.00,208.00 990.22,208.44 991.00,209.00 991.56,209.78 991.89,210.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E0D0.160.00" type="priority" x="840.00" y="200.00" incLanes="E0D0_0 E0D0_1" intLanes=":E0D0.160.00_0_0 :E0D0.160.00_0_1 :E0D0.160.00_0_2" shape="844.00,208.00 844.00,201.60 840.97,200.77 839.03,199.23 837.79,198.64 836.00,198.40 836.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0E1.160.00" type="priority" x="1000.00" y="360.00" incLanes="E0E1_0 E0E1_1" intLanes=":E0E1.160.00_0_0 :E0E1.160.00_0_1 :E0E1.160.00_0_2" shape="998.40,364.00 1008.00,364.00 1008.00,356.00 1001.60,356.00 1000.77,359.03 999.23,360.97 998.64,362.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1000.00" y="400.00" incLanes="E2E1.160.00_0 E2E1.160.00_1 E2E1.160.00_2 right1E1.160.00_0 right1E1.160.00_1 right1E1.160.00_2 E0E1.160.00_0 E0E1.160.00_1 E0E1.160.00_2 D1E1.160.00_0 D1E1.160.00_1 D1E1.160.00_2" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_20_0 :E1_21_0 :E1_5_0 :E1_6_0 :E1_6_1 :E1_22_0 :E1_23_0 :E1_10_0 :E1_11_0 :E1_11_1 :E1_24_0 :E1_25_0 :E1_15_0 :E1_16_0 :E1_16_1 :E1_26_0 :E1_27_0" shape="992.00,412.00 1008.00,412.00 1008.44,409.78 1009.00,409.00 1009.78,408.44 1010.78,408.11 1012.00,408.00 1012.00,392.00 1009.78,391.56 1009.00,391.00 1008.44,390.22 1008.11,389.22 1008.00,388.00 992.00,388.00 991.56,390.22 991.00,391.00 990.22,391.56 989.22,391.89 988.00,392.00 988.00,408.00 990.22,408.44 991.00,409.00 991.56,409.78 991.89,410.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E1D1.160.00" type="priority" x="840.00" y="400.00" incLanes="E1D1_0 E1D1_1" intLanes=":E1D1.160.00_0_0 :E1D1.160.00_0_1 :E1D1.160.00_0_2" shape="844.00,408.00 844.00,401.60 840.97,400.77 839.03,399.23 837.79,398.64 836.00,398.40 836.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1E0.160.00" type="priority" x="1000.00" y="240.00" incLanes="E1E0_0 E1E0_1" intLanes=":E1E0.160.00_0_0 :E1E0.160.00_0_1 :E1E0.160.00_0_2" shape="992.00,244.00 998.40,244.00 999.23,240.97 1000.77,239.03 1001.36,237.79 1001.60,236.00 992.00,236.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1E2.160.00" type="priority" x="1000.00" y="560.00" incLanes="E1E2_0 E1E2_1" intLanes=":E1E2.160.00_0_0 :E1E2.160.00_0_1 :E1E2.160.00_0_2" shape="998.40,564.00 1008.00,564.00 1008.00,556.00 1001.60,556.00 1000.77,559.03 999.23,560.97 998.64,562.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1000.00" y="600.00" incLanes="E3E2.160.00_0 E3E2.160.00_1 E3E2.160.00_2 right2E2.160.00_0 right2E2.160.00_1 right2E2.160.00_2 E1E2.160.00_0 E1E2.160.00_1 E1E2.160.00_2 D2E2.160.00_0 D2E2.160.00_1 D2E2.160.00_2" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_20_0 :E2_21_0 :E2_5_0 :E2_6_0 :E2_6_1 :E2_22_0 :E2_23_0 :E2_10_0 :E2_11_0 :E2_11_1 :E2_24_0 :E2_25_0 :E2_15_0 :E2_16_0 :E2_16_1 :E2_26_0 :E2_27_0" shape="992.00,612.00 1008.00,612.00 1008.44,609.78 1009.00,609.00 1009.78,608.44 1010.78,608.11 1012.00,608.00 1012.00,592.00 1009.78,591.56 1009.00,591.00 1008.44,590.22 1008.11,589.22 1008.00,588.00 992.00,588.00 991.56,590.22 991.00,591.00 990.22,591.56 989.22,591.89 988.00,592.00 988.00,608.00 990.22,608.44 991.00,609.00 991.56,609.78 991.89,610.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E2D2.160.00" type="priority" x="840.00" y="600.00" incLanes="E2D2_0 E2D2_1" intLanes=":E2D2.160.00_0_0 :E2D2.160.00_0_1 :E2D2.160.00_0_2" shape="844.00,608.00 844.00,601.60 840.97,600.77 839.03,599.23 837.79,598.64 836.00,598.40 836.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E2E1.160.00" type="priority" x="1000.00" y="440.00" incLanes="E2E1_0 E2E1_1" intLanes=":E2E1.160.00_0_0 :E2E1.160.00_0_1 :E2E1.160.00_0_2" shape="992.00,444.00 998.40,444.00 999.23,440.97 1000.77,439.03 1001.36,437.79 1001.60,436.00 992.00,436.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E2E3.160.00" type="priority" x="1000.00" y="760.00" incLanes="E2E3_0 E2E3_1" intLanes=":E2E3.160.00_0_0 :E2E3.160.00_0_1 :E2E3.160.00_0_2" shape="998.40,764.00 1008.00,764.00 1008.00,756.00 1001.60,756.00 1000.77,759.03 999.23,760.97 998.64,762.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="1000.00" y="800.00" incLanes="E4E3.160.00_0 E4E3.160.00_1 E4E3.160.00_2 right3E3.160.00_0 right3E3.160.00_1 right3E3.160.00_2 E2E3.160.00_0 E2E3.160.00_1 E2E3.160.00_2 D3E3.160.00_0 D3E3.160.00_1 D3E3.160.00_2" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_20_0 :E3_21_0 :E3_5_0 :E3_6_0 :E3_6_1 :E3_22_0 :E3_23_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_24_0 :E3_25_0 :E3_15_0 :E3_16_0 :E3_16_1 :E3_26_0 :E3_27_0" shape="992.00,812.00 1008.00,812.00 1008.44,809.78 1009.00,809.00 1009.78,808.44 1010.78,808.11 1012.00,808.00 1012.00,792.00 1009.78,791.56 1009.00,791.00 1008.44,790.22 1008.11,789.22 1008.00,788.00 992.00,788.00 991.56,790.22 991.00,791.00 990.22,791.56 989.22,791.89 988.00,792.00 988.00,808.00 990.22,808.44 991.00,809.00 991.56,809.78 991.89,810.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E3D3.160.00" type="priority" x="840.00" y="800.00" incLanes="E3D3_0 E3D3_1" intLanes=":E3D3.160.00_0_0 :E3D3.160.00_0_1 :E3D3.160.00_0_2" shape="844.00,808.00 844.00,801.60 840.97,800.77 839.03,799.23 837.79,798.64 836.00,798.40 836.00,808.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E3E2.160.00" type="priority" x="1000.00" y="640.00" incLanes="E3E2_0 E3E2_1" intLanes=":E3E2.160.00_0_0 :E3E2.160.00_0_1 :E3E2.160.00_0_2" shape="992.00,644.00 998.40,644.00 999.23,640.97 1000.77,639.03 1001.36,637.79 1001.60,636.00 992.00,636.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E3E4.160.00" type="priority" x="1000.00" y="960.00" incLanes="E3E4_0 E3E4_1" intLanes=":E3E4.160.00_0_0 :E3E4.160.00_0_1 :E3E4.160.00_0_2" shape="998.40,964.00 1008.00,964.00 1008.00,956.00 1001.60,956.00 1000.77,959.03 999.23,960.97 998.64,962.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E4" type="traffic_light" x="1000.00" y="1000.00" incLanes="top4E4.160.00_0 top4E4.160.00_1 top4E4.160.00_2 right4E4.160.00_0 right4E4.160.00_1 right4E4.160.00_2 E3E4.160.00_0 E3E4.160.00_1 E3E4.160.00_2 D4E4.160.00_0 D4E4.160.00_1 D4E4.160.00_2" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_20_0 :E4_21_0 :E4_5_0 :E4_6_0 :E4_6_1 :E4_22_0 :E4_23_0 :E4_10_0 :E4_11_0 :E4_11_1 :E4_24_0 :E4_25_0 :E4_15_0 :E4_16_0 :E4_16_1 :E4_26_0 :E4_27_0" shape="992.00,1012.00 1008.00,1012.00 1008.44,1009.78 1009.00,1009.00 1009.78,1008.44 1010.78,1008.11 1012.00,1008.00 1012.00,992.00 1009.78,991.56 1009.00,991.00 1008.44,990.22 1008.11,989.22 1008.00,988.00 992.00,988.00 991.56,990.22 991.00,991.00 990.22,991.56 989.22,991.89 988.00,992.00 988.00,1008.00 990.22,1008.44 991.00,1009.00 991.56,1009.78 991.89,1010.78">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E4D4.160.00" type="priority" x="840.00" y="1000.00" incLanes="E4D4_0 E4D4_1" intLanes=":E4D4.160.00_0_0 :E4D4.160.00_0_1 :E4D4.160.00_0_2" shape="844.00,1008.00 844.00,1001.60 840.97,1000.77 839.03,999.23 837.79,998.64 836.00,998.40 836.00,1008.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E4E3.160.00" type="priority" x="1000.00" y="840.00" incLanes="E4E3_0 E4E3_1" intLanes=":E4E3.160.00_0_0 :E4E3.160.00_0_1 :E4E3.160.00_0_2" shape="992.00,844.00 998.40,844.00 999.23,840.97 1000.77,839.03 1001.36,837.79 1001.60,836.00 992.00,836.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom0" type="priority" x="200.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes=":bottom0_0_0" shape="201.60,-0.00 192.00,0.00 198.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom0A0.160.00" type="priority" x="200.00" y="160.00" incLanes="bottom0A0_0 bottom0A0_1" intLanes=":bottom0A0.160.00_0_0 :bottom0A0.160.00_0_1 :bottom0A0.160.00_0_2" shape="198.40,164.00 208.00,164.00 208.00,156.00 201.60,156.00 200.77,159.03 199.23,160.97 198.64,162.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom1" type="priority" x="400.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes=":bottom1_0_0" shape="401.60,-0.00 392.00,0.00 398.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom1B0.160.00" type="priority" x="400.00" y="160.00" incLanes="bottom1B0_0 bottom1B0_1" intLanes=":bottom1B0.160.00_0_0 :bottom1B0.160.00_0_1 :bottom1B0.160.00_0_2" shape="398.40,164.00 408.00,164.00 408.00,156.00 401.60,156.00 400.77,159.03 399.23,160.97 398.64,162.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom2" type="priority" x="600.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes=":bottom2_0_0" shape="601.60,-0.00 592.00,0.00 598.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom2C0.160.00" type="priority" x="600.00" y="160.00" incLanes="bottom2C0_0 bottom2C0_1" intLanes=":bottom2C0.160.00_0_0 :bottom2C0.160.00_0_1 :bottom2C0.160.00_0_2" shape="598.40,164.00 608.00,164.00 608.00,156.00 601.60,156.00 600.77,159.03 599.23,160.97 598.64,162.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom3" type="priority" x="800.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes=":bottom3_0_0" shape="801.60,-0.00 792.00,0.00 798.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom3D0.160.00" type="priority" x="800.00" y="160.00" incLanes="bottom3D0_0 bottom3D0_1" intLanes=":bottom3D0.160.00_0_0 :bottom3D0.160.00_0_1 :bottom3D0.160.00_0_2" shape="798.40,164.00 808.00,164.00 808.00,156.00 801.60,156.00 800.77,159.03 799.23,160.97 798.64,162.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom4" type="priority" x="1000.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes=":bottom4_0_0" shape="1001.60,-0.00 992.00,0.00 998.40,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom4E0.160.00" type="priority" x="1000.00" y="160.00" incLanes="bottom4E0_0 bottom4E0_1" intLanes=":bottom4E0.160.00_0_0 :bottom4E0.160.00_0_1 :bottom4E0.160.00_0_2" shape="998.40,164.00 1008.00,164.00 1008.00,156.00 1001.60,156.00 1000.77,159.03 999.23,160.97 998.64,162.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left0" type="priority" x="0.00" y="200.00" incLanes="A0left0_0 A0left0_1" intLanes=":left0_0_0" shape="-0.00,198.40 0.00,208.00 0.00,201.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left0A0.160.00" type="priority" x="160.00" y="200.00" incLanes="left0A0_0 left0A0_1" intLanes=":left0A0.160.00_0_0 :left0A0.160.00_0_1 :left0A0.160.00_0_2" shape="164.00,201.60 164.00,192.00 156.00,192.00 156.00,198.40 159.03,199.23 160.97,200.77 162.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left1" type="priority" x="0.00" y="400.00" incLanes="A1left1_0 A1left1_1" intLanes=":left1_0_0" shape="-0.00,398.40 0.00,408.00 0.00,401.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left1A1.160.00" type="priority" x="160.00" y="400.00" incLanes="left1A1_0 left1A1_1" intLanes=":left1A1.160.00_0_0 :left1A1.160.00_0_1 :left1A1.160.00_0_2" shape="164.00,401.60 164.00,392.00 156.00,392.00 156.00,398.40 159.03,399.23 160.97,400.77 162.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left2" type="priority" x="0.00" y="600.00" incLanes="A2left2_0 A2left2_1" intLanes=":left2_0_0" shape="-0.00,598.40 0.00,608.00 0.00,601.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left2A2.160.00" type="priority" x="160.00" y="600.00" incLanes="left2A2_0 left2A2_1" intLanes=":left2A2.160.00_0_0 :left2A2.160.00_0_1 :left2A2.160.00_0_2" shape="164.00,601.60 164.00,592.00 156.00,592.00 156.00,598.40 159.03,599.23 160.97,600.77 162.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left3" type="priority" x="0.00" y="800.00" incLanes="A3left3_0 A3left3_1" intLanes=":left3_0_0" shape="-0.00,798.40 0.00,808.00 0.00,801.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left3A3.160.00" type="priority" x="160.00" y="800.00" incLanes="left3A3_0 left3A3_1" intLanes=":left3A3.160.00_0_0 :left3A3.160.00_0_1 :left3A3.160.00_0_2" shape="164.00,801.60 164.00,792.00 156.00,792.00 156.00,798.40 159.03,799.23 160.97,800.77 162.21,801.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left4" type="priority" x="0.00" y="1000.00" incLanes="A4left4_0 A4left4_1" intLanes=":left4_0_0" shape="-0.00,998.40 0.00,1008.00 0.00,1001.60" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left4A4.160.00" type="priority" x="160.00" y="1000.00" incLanes="left4A4_0 left4A4_1" intLanes=":left4A4.160.00_0_0 :left4A4.160.00_0_1 :left4A4.160.00_0_2" shape="164.00,1001.60 164.00,992.00 156.00,992.00 156.00,998.40 159.03,999.23 160.97,1000.77 162.21,1001.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right0" type="priority" x="1200.00" y="200.00" incLanes="E0right0_0 E0right0_1" intLanes=":right0_0_0" shape="1200.00,201.60 1200.00,192.00 1200.00,198.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right0E0.160.00" type="priority" x="1040.00" y="200.00" incLanes="right0E0_0 right0E0_1" intLanes=":right0E0.160.00_0_0 :right0E0.160.00_0_1 :right0E0.160.00_0_2" shape="1044.00,208.00 1044.00,201.60 1040.97,200.77 1039.03,199.23 1037.79,198.64 1036.00,198.40 1036.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right1" type="priority" x="1200.00" y="400.00" incLanes="E1right1_0 E1right1_1" intLanes=":right1_0_0" shape="1200.00,401.60 1200.00,392.00 1200.00,398.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right1E1.160.00" type="priority" x="1040.00" y="400.00" incLanes="right1E1_0 right1E1_1" intLanes=":right1E1.160.00_0_0 :right1E1.160.00_0_1 :right1E1.160.00_0_2" shape="1044.00,408.00 1044.00,401.60 1040.97,400.77 1039.03,399.23 1037.79,398.64 1036.00,398.40 1036.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right2" type="priority" x="1200.00" y="600.00" incLanes="E2right2_0 E2right2_1" intLanes=":right2_0_0" shape="1200.00,601.60 1200.00,592.00 1200.00,598.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right2E2.160.00" type="priority" x="1040.00" y="600.00" incLanes="right2E2_0 right2E2_1" intLanes=":right2E2.160.00_0_0 :right2E2.160.00_0_1 :right2E2.160.00_0_2" shape="1044.00,608.00 1044.00,601.60 1040.97,600.77 1039.03,599.23 1037.79,598.64 1036.00,598.40 1036.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right3" type="priority" x="1200.00" y="800.00" incLanes="E3right3_0 E3right3_1" intLanes=":right3_0_0" shape="1200.00,801.60 1200.00,792.00 1200.00,798.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right3E3.160.00" type="priority" x="1040.00" y="800.00" incLanes="right3E3_0 right3E3_1" intLanes=":right3E3.160.00_0_0 :right3E3.160.00_0_1 :right3E3.160.00_0_2" shape="1044.00,808.00 1044.00,801.60 1040.97,800.77 1039.03,799.23 1037.79,798.64 1036.00,798.40 1036.00,808.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right4" type="priority" x="1200.00" y="1000.00" incLanes="E4right4_0 E4right4_1" intLanes=":right4_0_0" shape="1200.00,1001.60 1200.00,992.00 1200.00,998.40" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right4E4.160.00" type="priority" x="1040.00" y="1000.00" incLanes="right4E4_0 right4E4_1" intLanes=":right4E4.160.00_0_0 :right4E4.160.00_0_1 :right4E4.160.00_0_2" shape="1044.00,1008.00 1044.00,1001.60 1040.97,1000.77 1039.03,999.23 1037.79,998.64 1036.00,998.40 1036.00,1008.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top0" type="priority" x="200.00" y="1200.00" incLanes="A4top0_0 A4top0_1" intLanes=":top0_0_0" shape="198.40,1200.00 208.00,1200.00 201.60,1200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top0A4.160.00" type="priority" x="200.00" y="1040.00" incLanes="top0A4_0 top0A4_1" intLanes=":top0A4.160.00_0_0 :top0A4.160.00_0_1 :top0A4.160.00_0_2" shape="192.00,1044.00 198.40,1044.00 199.23,1040.97 200.77,1039.03 201.36,1037.79 201.60,1036.00 192.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top1" type="priority" x="400.00" y="1200.00" incLanes="B4top1_0 B4top1_1" intLanes=":top1_0_0" shape="398.40,1200.00 408.00,1200.00 401.60,1200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top1B4.160.00" type="priority" x="400.00" y="1040.00" incLanes="top1B4_0 top1B4_1" intLanes=":top1B4.160.00_0_0 :top1B4.160.00_0_1 :top1B4.160.00_0_2" shape="392.00,1044.00 398.40,1044.00 399.23,1040.97 400.77,1039.03 401.36,1037.79 401.60,1036.00 392.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top2" type="priority" x="600.00" y="1200.00" incLanes="C4top2_0 C4top2_1" intLanes=":top2_0_0" shape="598.40,1200.00 608.00,1200.00 601.60,1200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top2C4.160.00" type="priority" x="600.00" y="1040.00" incLanes="top2C4_0 top2C4_1" intLanes=":top2C4.160.00_0_0 :top2C4.160.00_0_1 :top2C4.160.00_0_2" shape="592.00,1044.00 598.40,1044.00 599.23,1040.97 600.77,1039.03 601.36,1037.79 601.60,1036.00 592.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top3" type="priority" x="800.00" y="1200.00" incLanes="D4top3_0 D4top3_1" intLanes=":top3_0_0" shape="798.40,1200.00 808.00,1200.00 801.60,1200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top3D4.160.00" type="priority" x="800.00" y="1040.00" incLanes="top3D4_0 top3D4_1" intLanes=":top3D4.160.00_0_0 :top3D4.160.00_0_1 :top3D4.160.00_0_2" shape="792.00,1044.00 798.40,1044.00 799.23,1040.97 800.77,1039.03 801.36,1037.79 801.60,1036.00 792.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top4" type="priority" x="1000.00" y="1200.00" incLanes="E4top4_0 E4top4_1" intLanes=":top4_0_0" shape="998.40,1200.00 1008.00,1200.00 1001.60,1200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top4E4.160.00" type="priority" x="1000.00" y="1040.00" incLanes="top4E4_0 top4E4_1" intLanes=":top4E4.160.00_0_0 :top4E4.160.00_0_1 :top4E4.160.00_0_2" shape="992.00,1044.00 998.40,1044.00 999.23,1040.97 1000.77,1039.03 1001.36,1037.79 1001.60,1036.00 992.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A0_20_0" type="internal" x="200.71" y="205.74" incLanes=":A0_3_0 bottom0A0.160.00_0 bottom0A0.160.00_1" intLanes=":A0_6_0 :A0_6_1 :A0_8_0 :A0_9_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_16_0 :A0_16_1 :A0_18_0"/>
    <junction id=":A0_21_0" type="internal" x="200.80" y="210.80" incLanes=":A0_4_0 B0A0.160.00_0 bottom0A0.160.00_0 bottom0A0.160.00_1 left0A0.160.00_2" intLanes=":A0_5_0 :A0_11_0 :A0_11_1 :A0_18_0"/>
    <junction id=":A0_22_0" type="internal" x="205.74" y="199.29" incLanes=":A0_8_0 left0A0.160.00_0 left0A0.160.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_11_0 :A0_11_1 :A0_13_0 :A0_14_0 :A0_15_0 :A0_16_0 :A0_16_1"/>
    <junction id=":A0_23_0" type="internal" x="210.80" y="199.20" incLanes=":A0_9_0 A1A0.160.00_2 bottom0A0.160.00_0 left0A0.160.00_0 left0A0.160.00_1" intLanes=":A0_3_0 :A0_10_0 :A0_16_0 :A0_16_1"/>
    <junction id=":A0_24_0" type="internal" x="199.29" y="194.26" incLanes=":A0_13_0 A1A0.160.00_0 A1A0.160.00_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_6_0 :A0_6_1 :A0_8_0 :A0_16_0 :A0_16_1 :A0_18_0 :A0_19_0"/>
    <junction id=":A0_25_0" type="internal" x="199.20" y="189.20" incLanes=":A0_14_0 A1A0.160.00_0 A1A0.160.00_1 B0A0.160.00_2 left0A0.160.00_0" intLanes=":A0_1_0 :A0_1_1 :A0_8_0 :A0_15_0"/>
    <junction id=":A0_26_0" type="internal" x="194.26" y="200.71" incLanes=":A0_18_0 B0A0.160.00_0 B0A0.160.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_11_0 :A0_11_1 :A0_13_0"/>
    <junction id=":A0_27_0" type="internal" x="189.20" y="200.80" incLanes=":A0_19_0 A1A0.160.00_0 B0A0.160.00_0 B0A0.160.00_1 bottom0A0.160.00_2" intLanes=":A0_0_0 :A0_6_0 :A0_6_1 :A0_13_0"/>
    <junction id=":A1_20_0" type="internal" x="200.71" y="405.74" incLanes=":A1_3_0 A0A1.160.00_0 A0A1.160.00_1" intLanes=":A1_6_0 :A1_6_1 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_16_0 :A1_16_1 :A1_18_0"/>
    <junction id=":A1_21_0" type="internal" x="200.80" y="410.80" incLanes=":A1_4_0 A0A1.160.00_0 A0A1.160.00_1 B1A1.160.00_0 left1A1.160.00_2" intLanes=":A1_5_0 :A1_11_0 :A1_11_1 :A1_18_0"/>
    <junction id=":A1_22_0" type="internal" x="205.74" y="399.29" incLanes=":A1_8_0 left1A1.160.00_0 left1A1.160.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_16_1"/>
    <junction id=":A1_23_0" type="internal" x="210.80" y="399.20" incLanes=":A1_9_0 A0A1.160.00_0 A2A1.160.00_2 left1A1.160.00_0 left1A1.160.00_1" intLanes=":A1_3_0 :A1_10_0 :A1_16_0 :A1_16_1"/>
    <junction id=":A1_24_0" type="internal" x="199.29" y="394.26" incLanes=":A1_13_0 A2A1.160.00_0 A2A1.160.00_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_6_0 :A1_6_1 :A1_8_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_25_0" type="internal" x="199.20" y="389.20" incLanes=":A1_14_0 A2A1.160.00_0 A2A1.160.00_1 B1A1.160.00_2 left1A1.160.00_0" intLanes=":A1_1_0 :A1_1_1 :A1_8_0 :A1_15_0"/>
    <junction id=":A1_26_0" type="internal" x="194.26" y="400.71" incLanes=":A1_18_0 B1A1.160.00_0 B1A1.160.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_11_0 :A1_11_1 :A1_13_0"/>
    <junction id=":A1_27_0" type="internal" x="189.20" y="400.80" incLanes=":A1_19_0 A0A1.160.00_2 A2A1.160.00_0 B1A1.160.00_0 B1A1.160.00_1" intLanes=":A1_0_0 :A1_6_0 :A1_6_1 :A1_13_0"/>
    <junction id=":A2_20_0" type="internal" x="200.71" y="605.74" incLanes=":A2_3_0 A1A2.160.00_0 A1A2.160.00_1" intLanes=":A2_6_0 :A2_6_1 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_11_1 :A2_16_0 :A2_16_1 :A2_18_0"/>
    <junction id=":A2_21_0" type="internal" x="200.80" y="610.80" incLanes=":A2_4_0 A1A2.160.00_0 A1A2.160.00_1 B2A2.160.00_0 left2A2.160.00_2" intLanes=":A2_5_0 :A2_11_0 :A2_11_1 :A2_18_0"/>
    <junction id=":A2_22_0" type="internal" x="205.74" y="599.29" incLanes=":A2_8_0 left2A2.160.00_0 left2A2.160.00_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_11_0 :A2_11_1 :A2_13_0 :A2_14_0 :A2_15_0 :A2_16_0 :A2_16_1"/>
    <junction id=":A2_23_0" type="internal" x="210.80" y="599.20" incLanes=":A2_9_0 A1A2.160.00_0 A3A2.160.00_2 left2A2.160.00_0 left2A2.160.00_1" intLanes=":A2_3_0 :A2_10_0 :A2_16_0 :A2_16_1"/>
    <junction id=":A2_24_0" type="internal" x="199.29" y="594.26" incLanes=":A2_13_0 A3A2.160.00_0 A3A2.160.00_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_6_0 :A2_6_1 :A2_8_0 :A2_16_0 :A2_16_1 :A2_18_0 :A2_19_0"/>
    <junction id=":A2_25_0" type="internal" x="199.20" y="589.20" incLanes=":A2_14_0 A3A2.160.00_0 A3A2.160.00_1 B2A2.160.00_2 left2A2.160.00_0" intLanes=":A2_1_0 :A2_1_1 :A2_8_0 :A2_15_0"/>
    <junction id=":A2_26_0" type="internal" x="194.26" y="600.71" incLanes=":A2_18_0 B2A2.160.00_0 B2A2.160.00_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_6_1 :A2_11_0 :A2_11_1 :A2_13_0"/>
    <junction id=":A2_27_0" type="internal" x="189.20" y="600.80" incLanes=":A2_19_0 A1A2.160.00_2 A3A2.160.00_0 B2A2.160.00_0 B2A2.160.00_1" intLanes=":A2_0_0 :A2_6_0 :A2_6_1 :A2_13_0"/>
    <junction id=":A3_20_0" type="internal" x="200.71" y="805.74" incLanes=":A3_3_0 A2A3.160.00_0 A2A3.160.00_1" intLanes=":A3_6_0 :A3_6_1 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_11_1 :A3_16_0 :A3_16_1 :A3_18_0"/>
    <junction id=":A3_21_0" type="internal" x="200.80" y="810.80" incLanes=":A3_4_0 A2A3.160.00_0 A2A3.160.00_1 B3A3.160.00_0 left3A3.160.00_2" intLanes=":A3_5_0 :A3_11_0 :A3_11_1 :A3_18_0"/>
    <junction id=":A3_22_0" type="internal" x="205.74" y="799.29" incLanes=":A3_8_0 left3A3.160.00_0 left3A3.160.00_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_11_0 :A3_11_1 :A3_13_0 :A3_14_0 :A3_15_0 :A3_16_0 :A3_16_1"/>
    <junction id=":A3_23_0" type="internal" x="210.80" y="799.20" incLanes=":A3_9_0 A2A3.160.00_0 A4A3.160.00_2 left3A3.160.00_0 left3A3.160.00_1" intLanes=":A3_3_0 :A3_10_0 :A3_16_0 :A3_16_1"/>
    <junction id=":A3_24_0" type="internal" x="199.29" y="794.26" incLanes=":A3_13_0 A4A3.160.00_0 A4A3.160.00_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_6_0 :A3_6_1 :A3_8_0 :A3_16_0 :A3_16_1 :A3_18_0 :A3_19_0"/>
    <junction id=":A3_25_0" type="internal" x="199.20" y="789.20" incLanes=":A3_14_0 A4A3.160.00_0 A4A3.160.00_1 B3A3.160.00_2 left3A3.160.00_0" intLanes=":A3_1_0 :A3_1_1 :A3_8_0 :A3_15_0"/>
    <junction id=":A3_26_0" type="internal" x="194.26" y="800.71" incLanes=":A3_18_0 B3A3.160.00_0 B3A3.160.00_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1 :A3_11_0 :A3_11_1 :A3_13_0"/>
    <junction id=":A3_27_0" type="internal" x="189.20" y="800.80" incLanes=":A3_19_0 A2A3.160.00_2 A4A3.160.00_0 B3A3.160.00_0 B3A3.160.00_1" intLanes=":A3_0_0 :A3_6_0 :A3_6_1 :A3_13_0"/>
    <junction id=":A4_20_0" type="internal" x="200.71" y="1005.74" incLanes=":A4_3_0 A3A4.160.00_0 A3A4.160.00_1" intLanes=":A4_6_0 :A4_6_1 :A4_8_0 :A4_9_0 :A4_10_0 :A4_11_0 :A4_11_1 :A4_16_0 :A4_16_1 :A4_18_0"/>
    <junction id=":A4_21_0" type="internal" x="200.80" y="1010.80" incLanes=":A4_4_0 A3A4.160.00_0 A3A4.160.00_1 B4A4.160.00_0 left4A4.160.00_2" intLanes=":A4_5_0 :A4_11_0 :A4_11_1 :A4_18_0"/>
    <junction id=":A4_22_0" type="internal" x="205.74" y="999.29" incLanes=":A4_8_0 left4A4.160.00_0 left4A4.160.00_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_11_0 :A4_11_1 :A4_13_0 :A4_14_0 :A4_15_0 :A4_16_0 :A4_16_1"/>
    <junction id=":A4_23_0" type="internal" x="210.80" y="999.20" incLanes=":A4_9_0 A3A4.160.00_0 left4A4.160.00_0 left4A4.160.00_1 top0A4.160.00_2" intLanes=":A4_3_0 :A4_10_0 :A4_16_0 :A4_16_1"/>
    <junction id=":A4_24_0" type="internal" x="199.29" y="994.26" incLanes=":A4_13_0 top0A4.160.00_0 top0A4.160.00_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_6_0 :A4_6_1 :A4_8_0 :A4_16_0 :A4_16_1 :A4_18_0 :A4_19_0"/>
    <junction id=":A4_25_0" type="internal" x="199.20" y="989.20" incLanes=":A4_14_0 B4A4.160.00_2 left4A4.160.00_0 top0A4.160.00_0 top0A4.160.00_1" intLanes=":A4_1_0 :A4_1_1 :A4_8_0 :A4_15_0"/>
    <junction id=":A4_26_0" type="internal" x="194.26" y="1000.71" incLanes=":A4_18_0 B4A4.160.00_0 B4A4.160.00_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_4_0 :A4_5_0 :A4_6_0 :A4_6_1 :A4_11_0 :A4_11_1 :A4_13_0"/>
    <junction id=":A4_27_0" type="internal" x="189.20" y="1000.80" incLanes=":A4_19_0 A3A4.160.00_2 B4A4.160.00_0 B4A4.160.00_1 top0A4.160.00_0" intLanes=":A4_0_0 :A4_6_0 :A4_6_1 :A4_13_0"/>
    <junction id=":B0_20_0" type="internal" x="400.71" y="205.74" incLanes=":B0_3_0 bottom1B0.160.00_0 bottom1B0.160.00_1" intLanes=":B0_6_0 :B0_6_1 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_11_1 :B0_16_0 :B0_16_1 :B0_18_0"/>
    <junction id=":B0_21_0" type="internal" x="400.80" y="210.80" incLanes=":B0_4_0 A0B0.160.00_2 C0B0.160.00_0 bottom1B0.160.00_0 bottom1B0.160.00_1" intLanes=":B0_5_0 :B0_11_0 :B0_11_1 :B0_18_0"/>
    <junction id=":B0_22_0" type="internal" x="405.74" y="199.29" incLanes=":B0_8_0 A0B0.160.00_0 A0B0.160.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_11_0 :B0_11_1 :B0_13_0 :B0_14_0 :B0_15_0 :B0_16_0 :B0_16_1"/>
    <junction id=":B0_23_0" type="internal" x="410.80" y="199.20" incLanes=":B0_9_0 A0B0.160.00_0 A0B0.160.00_1 B1B0.160.00_2 bottom1B0.160.00_0" intLanes=":B0_3_0 :B0_10_0 :B0_16_0 :B0_16_1"/>
    <junction id=":B0_24_0" type="internal" x="399.29" y="194.26" incLanes=":B0_13_0 B1B0.160.00_0 B1B0.160.00_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_6_0 :B0_6_1 :B0_8_0 :B0_16_0 :B0_16_1 :B0_18_0 :B0_19_0"/>
    <junction id=":B0_25_0" type="internal" x="399.20" y="189.20" incLanes=":B0_14_0 A0B0.160.00_0 B1B0.160.00_0 B1B0.160.00_1 C0B0.160.00_2" intLanes=":B0_1_0 :B0_1_1 :B0_8_0 :B0_15_0"/>
    <junction id=":B0_26_0" type="internal" x="394.26" y="200.71" incLanes=":B0_18_0 C0B0.160.00_0 C0B0.160.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_6_1 :B0_11_0 :B0_11_1 :B0_13_0"/>
    <junction id=":B0_27_0" type="internal" x="389.20" y="200.80" incLanes=":B0_19_0 B1B0.160.00_0 C0B0.160.00_0 C0B0.160.00_1 bottom1B0.160.00_2" intLanes=":B0_0_0 :B0_6_0 :B0_6_1 :B0_13_0"/>
    <junction id=":B1_20_0" type="internal" x="400.71" y="405.74" incLanes=":B1_3_0 B0B1.160.00_0 B0B1.160.00_1" intLanes=":B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_16_0 :B1_16_1 :B1_18_0"/>
    <junction id=":B1_21_0" type="internal" x="400.80" y="410.80" incLanes=":B1_4_0 A1B1.160.00_2 B0B1.160.00_0 B0B1.160.00_1 C1B1.160.00_0" intLanes=":B1_5_0 :B1_11_0 :B1_11_1 :B1_18_0"/>
    <junction id=":B1_22_0" type="internal" x="405.74" y="399.29" incLanes=":B1_8_0 A1B1.160.00_0 A1B1.160.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_23_0" type="internal" x="410.80" y="399.20" incLanes=":B1_9_0 A1B1.160.00_0 A1B1.160.00_1 B0B1.160.00_0 B2B1.160.00_2" intLanes=":B1_3_0 :B1_10_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_24_0" type="internal" x="399.29" y="394.26" incLanes=":B1_13_0 B2B1.160.00_0 B2B1.160.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_6_1 :B1_8_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0"/>
    <junction id=":B1_25_0" type="internal" x="399.20" y="389.20" incLanes=":B1_14_0 A1B1.160.00_0 B2B1.160.00_0 B2B1.160.00_1 C1B1.160.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_8_0 :B1_15_0"/>
    <junction id=":B1_26_0" type="internal" x="394.26" y="400.71" incLanes=":B1_18_0 C1B1.160.00_0 C1B1.160.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_11_0 :B1_11_1 :B1_13_0"/>
    <junction id=":B1_27_0" type="internal" x="389.20" y="400.80" incLanes=":B1_19_0 B0B1.160.00_2 B2B1.160.00_0 C1B1.160.00_0 C1B1.160.00_1" intLanes=":B1_0_0 :B1_6_0 :B1_6_1 :B1_13_0"/>
    <junction id=":B2_20_0" type="internal" x="400.71" y="605.74" incLanes=":B2_3_0 B1B2.160.00_0 B1B2.160.00_1" intLanes=":B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_16_0 :B2_16_1 :B2_18_0"/>
    <junction id=":B2_21_0" type="internal" x="400.80" y="610.80" incLanes=":B2_4_0 A2B2.160.00_2 B1B2.160.00_0 B1B2.160.00_1 C2B2.160.00_0" intLanes=":B2_5_0 :B2_11_0 :B2_11_1 :B2_18_0"/>
    <junction id=":B2_22_0" type="internal" x="405.74" y="599.29" incLanes=":B2_8_0 A2B2.160.00_0 A2B2.160.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_11_0 :B2_11_1 :B2_13_0 :B2_14_0 :B2_15_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_23_0" type="internal" x="410.80" y="599.20" incLanes=":B2_9_0 A2B2.160.00_0 A2B2.160.00_1 B1B2.160.00_0 B3B2.160.00_2" intLanes=":B2_3_0 :B2_10_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_24_0" type="internal" x="399.29" y="594.26" incLanes=":B2_13_0 B3B2.160.00_0 B3B2.160.00_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_6_1 :B2_8_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0"/>
    <junction id=":B2_25_0" type="internal" x="399.20" y="589.20" incLanes=":B2_14_0 A2B2.160.00_0 B3B2.160.00_0 B3B2.160.00_1 C2B2.160.00_2" intLanes=":B2_1_0 :B2_1_1 :B2_8_0 :B2_15_0"/>
    <junction id=":B2_26_0" type="internal" x="394.26" y="600.71" incLanes=":B2_18_0 C2B2.160.00_0 C2B2.160.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_11_0 :B2_11_1 :B2_13_0"/>
    <junction id=":B2_27_0" type="internal" x="389.20" y="600.80" incLanes=":B2_19_0 B1B2.160.00_2 B3B2.160.00_0 C2B2.160.00_0 C2B2.160.00_1" intLanes=":B2_0_0 :B2_6_0 :B2_6_1 :B2_13_0"/>
    <junction id=":B3_20_0" type="internal" x="400.71" y="805.74" incLanes=":B3_3_0 B2B3.160.00_0 B2B3.160.00_1" intLanes=":B3_6_0 :B3_6_1 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_16_0 :B3_16_1 :B3_18_0"/>
    <junction id=":B3_21_0" type="internal" x="400.80" y="810.80" incLanes=":B3_4_0 A3B3.160.00_2 B2B3.160.00_0 B2B3.160.00_1 C3B3.160.00_0" intLanes=":B3_5_0 :B3_11_0 :B3_11_1 :B3_18_0"/>
    <junction id=":B3_22_0" type="internal" x="405.74" y="799.29" incLanes=":B3_8_0 A3B3.160.00_0 A3B3.160.00_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_11_0 :B3_11_1 :B3_13_0 :B3_14_0 :B3_15_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_23_0" type="internal" x="410.80" y="799.20" incLanes=":B3_9_0 A3B3.160.00_0 A3B3.160.00_1 B2B3.160.00_0 B4B3.160.00_2" intLanes=":B3_3_0 :B3_10_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_24_0" type="internal" x="399.29" y="794.26" incLanes=":B3_13_0 B4B3.160.00_0 B4B3.160.00_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_6_0 :B3_6_1 :B3_8_0 :B3_16_0 :B3_16_1 :B3_18_0 :B3_19_0"/>
    <junction id=":B3_25_0" type="internal" x="399.20" y="789.20" incLanes=":B3_14_0 A3B3.160.00_0 B4B3.160.00_0 B4B3.160.00_1 C3B3.160.00_2" intLanes=":B3_1_0 :B3_1_1 :B3_8_0 :B3_15_0"/>
    <junction id=":B3_26_0" type="internal" x="394.26" y="800.71" incLanes=":B3_18_0 C3B3.160.00_0 C3B3.160.00_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_11_0 :B3_11_1 :B3_13_0"/>
    <junction id=":B3_27_0" type="internal" x="389.20" y="800.80" incLanes=":B3_19_0 B2B3.160.00_2 B4B3.160.00_0 C3B3.160.00_0 C3B3.160.00_1" intLanes=":B3_0_0 :B3_6_0 :B3_6_1 :B3_13_0"/>
    <junction id=":B4_20_0" type="internal" x="400.71" y="1005.74" incLanes=":B4_3_0 B3B4.160.00_0 B3B4.160.00_1" intLanes=":B4_6_0 :B4_6_1 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_16_0 :B4_16_1 :B4_18_0"/>
    <junction id=":B4_21_0" type="internal" x="400.80" y="1010.80" incLanes=":B4_4_0 A4B4.160.00_2 B3B4.160.00_0 B3B4.160.00_1 C4B4.160.00_0" intLanes=":B4_5_0 :B4_11_0 :B4_11_1 :B4_18_0"/>
    <junction id=":B4_22_0" type="internal" x="405.74" y="999.29" incLanes=":B4_8_0 A4B4.160.00_0 A4B4.160.00_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_11_0 :B4_11_1 :B4_13_0 :B4_14_0 :B4_15_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_23_0" type="internal" x="410.80" y="999.20" incLanes=":B4_9_0 A4B4.160.00_0 A4B4.160.00_1 B3B4.160.00_0 top1B4.160.00_2" intLanes=":B4_3_0 :B4_10_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_24_0" type="internal" x="399.29" y="994.26" incLanes=":B4_13_0 top1B4.160.00_0 top1B4.160.00_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_6_0 :B4_6_1 :B4_8_0 :B4_16_0 :B4_16_1 :B4_18_0 :B4_19_0"/>
    <junction id=":B4_25_0" type="internal" x="399.20" y="989.20" incLanes=":B4_14_0 A4B4.160.00_0 C4B4.160.00_2 top1B4.160.00_0 top1B4.160.00_1" intLanes=":B4_1_0 :B4_1_1 :B4_8_0 :B4_15_0"/>
    <junction id=":B4_26_0" type="internal" x="394.26" y="1000.71" incLanes=":B4_18_0 C4B4.160.00_0 C4B4.160.00_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_27_0" type="internal" x="389.20" y="1000.80" incLanes=":B4_19_0 B3B4.160.00_2 C4B4.160.00_0 C4B4.160.00_1 top1B4.160.00_0" intLanes=":B4_0_0 :B4_6_0 :B4_6_1 :B4_13_0"/>
    <junction id=":C0_20_0" type="internal" x="600.71" y="205.74" incLanes=":C0_3_0 bottom2C0.160.00_0 bottom2C0.160.00_1" intLanes=":C0_6_0 :C0_6_1 :C0_8_0 :C0_9_0 :C0_10_0 :C0_11_0 :C0_11_1 :C0_16_0 :C0_16_1 :C0_18_0"/>
    <junction id=":C0_21_0" type="internal" x="600.80" y="210.80" incLanes=":C0_4_0 B0C0.160.00_2 D0C0.160.00_0 bottom2C0.160.00_0 bottom2C0.160.00_1" intLanes=":C0_5_0 :C0_11_0 :C0_11_1 :C0_18_0"/>
    <junction id=":C0_22_0" type="internal" x="605.74" y="199.29" incLanes=":C0_8_0 B0C0.160.00_0 B0C0.160.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_11_0 :C0_11_1 :C0_13_0 :C0_14_0 :C0_15_0 :C0_16_0 :C0_16_1"/>
    <junction id=":C0_23_0" type="internal" x="610.80" y="199.20" incLanes=":C0_9_0 B0C0.160.00_0 B0C0.160.00_1 C1C0.160.00_2 bottom2C0.160.00_0" intLanes=":C0_3_0 :C0_10_0 :C0_16_0 :C0_16_1"/>
    <junction id=":C0_24_0" type="internal" x="599.29" y="194.26" incLanes=":C0_13_0 C1C0.160.00_0 C1C0.160.00_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_6_0 :C0_6_1 :C0_8_0 :C0_16_0 :C0_16_1 :C0_18_0 :C0_19_0"/>
    <junction id=":C0_25_0" type="internal" x="599.20" y="189.20" incLanes=":C0_14_0 B0C0.160.00_0 C1C0.160.00_0 C1C0.160.00_1 D0C0.160.00_2" intLanes=":C0_1_0 :C0_1_1 :C0_8_0 :C0_15_0"/>
    <junction id=":C0_26_0" type="internal" x="594.26" y="200.71" incLanes=":C0_18_0 D0C0.160.00_0 D0C0.160.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_6_0 :C0_6_1 :C0_11_0 :C0_11_1 :C0_13_0"/>
    <junction id=":C0_27_0" type="internal" x="589.20" y="200.80" incLanes=":C0_19_0 C1C0.160.00_0 D0C0.160.00_0 D0C0.160.00_1 bottom2C0.160.00_2" intLanes=":C0_0_0 :C0_6_0 :C0_6_1 :C0_13_0"/>
    <junction id=":C1_20_0" type="internal" x="600.71" y="405.74" incLanes=":C1_3_0 C0C1.160.00_0 C0C1.160.00_1" intLanes=":C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_16_0 :C1_16_1 :C1_18_0"/>
    <junction id=":C1_21_0" type="internal" x="600.80" y="410.80" incLanes=":C1_4_0 B1C1.160.00_2 C0C1.160.00_0 C0C1.160.00_1 D1C1.160.00_0" intLanes=":C1_5_0 :C1_11_0 :C1_11_1 :C1_18_0"/>
    <junction id=":C1_22_0" type="internal" x="605.74" y="399.29" incLanes=":C1_8_0 B1C1.160.00_0 B1C1.160.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_23_0" type="internal" x="610.80" y="399.20" incLanes=":C1_9_0 B1C1.160.00_0 B1C1.160.00_1 C0C1.160.00_0 C2C1.160.00_2" intLanes=":C1_3_0 :C1_10_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_24_0" type="internal" x="599.29" y="394.26" incLanes=":C1_13_0 C2C1.160.00_0 C2C1.160.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_25_0" type="internal" x="599.20" y="389.20" incLanes=":C1_14_0 B1C1.160.00_0 C2C1.160.00_0 C2C1.160.00_1 D1C1.160.00_2" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_15_0"/>
    <junction id=":C1_26_0" type="internal" x="594.26" y="400.71" incLanes=":C1_18_0 D1C1.160.00_0 D1C1.160.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_11_0 :C1_11_1 :C1_13_0"/>
    <junction id=":C1_27_0" type="internal" x="589.20" y="400.80" incLanes=":C1_19_0 C0C1.160.00_2 C2C1.160.00_0 D1C1.160.00_0 D1C1.160.00_1" intLanes=":C1_0_0 :C1_6_0 :C1_6_1 :C1_13_0"/>
    <junction id=":C2_20_0" type="internal" x="600.71" y="605.74" incLanes=":C2_3_0 C1C2.160.00_0 C1C2.160.00_1" intLanes=":C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_16_0 :C2_16_1 :C2_18_0"/>
    <junction id=":C2_21_0" type="internal" x="600.80" y="610.80" incLanes=":C2_4_0 B2C2.160.00_2 C1C2.160.00_0 C1C2.160.00_1 D2C2.160.00_0" intLanes=":C2_5_0 :C2_11_0 :C2_11_1 :C2_18_0"/>
    <junction id=":C2_22_0" type="internal" x="605.74" y="599.29" incLanes=":C2_8_0 B2C2.160.00_0 B2C2.160.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_11_0 :C2_11_1 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_23_0" type="internal" x="610.80" y="599.20" incLanes=":C2_9_0 B2C2.160.00_0 B2C2.160.00_1 C1C2.160.00_0 C3C2.160.00_2" intLanes=":C2_3_0 :C2_10_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_24_0" type="internal" x="599.29" y="594.26" incLanes=":C2_13_0 C3C2.160.00_0 C3C2.160.00_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_25_0" type="internal" x="599.20" y="589.20" incLanes=":C2_14_0 B2C2.160.00_0 C3C2.160.00_0 C3C2.160.00_1 D2C2.160.00_2" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_15_0"/>
    <junction id=":C2_26_0" type="internal" x="594.26" y="600.71" incLanes=":C2_18_0 D2C2.160.00_0 D2C2.160.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_11_0 :C2_11_1 :C2_13_0"/>
    <junction id=":C2_27_0" type="internal" x="589.20" y="600.80" incLanes=":C2_19_0 C1C2.160.00_2 C3C2.160.00_0 D2C2.160.00_0 D2C2.160.00_1" intLanes=":C2_0_0 :C2_6_0 :C2_6_1 :C2_13_0"/>
    <junction id=":C3_20_0" type="internal" x="600.71" y="805.74" incLanes=":C3_3_0 C2C3.160.00_0 C2C3.160.00_1" intLanes=":C3_6_0 :C3_6_1 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_16_0 :C3_16_1 :C3_18_0"/>
    <junction id=":C3_21_0" type="internal" x="600.80" y="810.80" incLanes=":C3_4_0 B3C3.160.00_2 C2C3.160.00_0 C2C3.160.00_1 D3C3.160.00_0" intLanes=":C3_5_0 :C3_11_0 :C3_11_1 :C3_18_0"/>
    <junction id=":C3_22_0" type="internal" x="605.74" y="799.29" incLanes=":C3_8_0 B3C3.160.00_0 B3C3.160.00_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_11_0 :C3_11_1 :C3_13_0 :C3_14_0 :C3_15_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_23_0" type="internal" x="610.80" y="799.20" incLanes=":C3_9_0 B3C3.160.00_0 B3C3.160.00_1 C2C3.160.00_0 C4C3.160.00_2" intLanes=":C3_3_0 :C3_10_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_24_0" type="internal" x="599.29" y="794.26" incLanes=":C3_13_0 C4C3.160.00_0 C4C3.160.00_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_6_0 :C3_6_1 :C3_8_0 :C3_16_0 :C3_16_1 :C3_18_0 :C3_19_0"/>
    <junction id=":C3_25_0" type="internal" x="599.20" y="789.20" incLanes=":C3_14_0 B3C3.160.00_0 C4C3.160.00_0 C4C3.160.00_1 D3C3.160.00_2" intLanes=":C3_1_0 :C3_1_1 :C3_8_0 :C3_15_0"/>
    <junction id=":C3_26_0" type="internal" x="594.26" y="800.71" incLanes=":C3_18_0 D3C3.160.00_0 D3C3.160.00_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_27_0" type="internal" x="589.20" y="800.80" incLanes=":C3_19_0 C2C3.160.00_2 C4C3.160.00_0 D3C3.160.00_0 D3C3.160.00_1" intLanes=":C3_0_0 :C3_6_0 :C3_6_1 :C3_13_0"/>
    <junction id=":C4_20_0" type="internal" x="600.71" y="1005.74" incLanes=":C4_3_0 C3C4.160.00_0 C3C4.160.00_1" intLanes=":C4_6_0 :C4_6_1 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_16_0 :C4_16_1 :C4_18_0"/>
    <junction id=":C4_21_0" type="internal" x="600.80" y="1010.80" incLanes=":C4_4_0 B4C4.160.00_2 C3C4.160.00_0 C3C4.160.00_1 D4C4.160.00_0" intLanes=":C4_5_0 :C4_11_0 :C4_11_1 :C4_18_0"/>
    <junction id=":C4_22_0" type="internal" x="605.74" y="999.29" incLanes=":C4_8_0 B4C4.160.00_0 B4C4.160.00_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_11_0 :C4_11_1 :C4_13_0 :C4_14_0 :C4_15_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_23_0" type="internal" x="610.80" y="999.20" incLanes=":C4_9_0 B4C4.160.00_0 B4C4.160.00_1 C3C4.160.00_0 top2C4.160.00_2" intLanes=":C4_3_0 :C4_10_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_24_0" type="internal" x="599.29" y="994.26" incLanes=":C4_13_0 top2C4.160.00_0 top2C4.160.00_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_6_0 :C4_6_1 :C4_8_0 :C4_16_0 :C4_16_1 :C4_18_0 :C4_19_0"/>
    <junction id=":C4_25_0" type="internal" x="599.20" y="989.20" incLanes=":C4_14_0 B4C4.160.00_0 D4C4.160.00_2 top2C4.160.00_0 top2C4.160.00_1" intLanes=":C4_1_0 :C4_1_1 :C4_8_0 :C4_15_0"/>
    <junction id=":C4_26_0" type="internal" x="594.26" y="1000.71" incLanes=":C4_18_0 D4C4.160.00_0 D4C4.160.00_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_27_0" type="internal" x="589.20" y="1000.80" incLanes=":C4_19_0 C3C4.160.00_2 D4C4.160.00_0 D4C4.160.00_1 top2C4.160.00_0" intLanes=":C4_0_0 :C4_6_0 :C4_6_1 :C4_13_0"/>
    <junction id=":D0_20_0" type="internal" x="800.71" y="205.74" incLanes=":D0_3_0 bottom3D0.160.00_0 bottom3D0.160.00_1" intLanes=":D0_6_0 :D0_6_1 :D0_8_0 :D0_9_0 :D0_10_0 :D0_11_0 :D0_11_1 :D0_16_0 :D0_16_1 :D0_18_0"/>
    <junction id=":D0_21_0" type="internal" x="800.80" y="210.80" incLanes=":D0_4_0 C0D0.160.00_2 E0D0.160.00_0 bottom3D0.160.00_0 bottom3D0.160.00_1" intLanes=":D0_5_0 :D0_11_0 :D0_11_1 :D0_18_0"/>
    <junction id=":D0_22_0" type="internal" x="805.74" y="199.29" incLanes=":D0_8_0 C0D0.160.00_0 C0D0.160.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_11_0 :D0_11_1 :D0_13_0 :D0_14_0 :D0_15_0 :D0_16_0 :D0_16_1"/>
    <junction id=":D0_23_0" type="internal" x="810.80" y="199.20" incLanes=":D0_9_0 C0D0.160.00_0 C0D0.160.00_1 D1D0.160.00_2 bottom3D0.160.00_0" intLanes=":D0_3_0 :D0_10_0 :D0_16_0 :D0_16_1"/>
    <junction id=":D0_24_0" type="internal" x="799.29" y="194.26" incLanes=":D0_13_0 D1D0.160.00_0 D1D0.160.00_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_6_0 :D0_6_1 :D0_8_0 :D0_16_0 :D0_16_1 :D0_18_0 :D0_19_0"/>
    <junction id=":D0_25_0" type="internal" x="799.20" y="189.20" incLanes=":D0_14_0 C0D0.160.00_0 D1D0.160.00_0 D1D0.160.00_1 E0D0.160.00_2" intLanes=":D0_1_0 :D0_1_1 :D0_8_0 :D0_15_0"/>
    <junction id=":D0_26_0" type="internal" x="794.26" y="200.71" incLanes=":D0_18_0 E0D0.160.00_0 E0D0.160.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_6_0 :D0_6_1 :D0_11_0 :D0_11_1 :D0_13_0"/>
    <junction id=":D0_27_0" type="internal" x="789.20" y="200.80" incLanes=":D0_19_0 D1D0.160.00_0 E0D0.160.00_0 E0D0.160.00_1 bottom3D0.160.00_2" intLanes=":D0_0_0 :D0_6_0 :D0_6_1 :D0_13_0"/>
    <junction id=":D1_20_0" type="internal" x="800.71" y="405.74" incLanes=":D1_3_0 D0D1.160.00_0 D0D1.160.00_1" intLanes=":D1_6_0 :D1_6_1 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_16_0 :D1_16_1 :D1_18_0"/>
    <junction id=":D1_21_0" type="internal" x="800.80" y="410.80" incLanes=":D1_4_0 C1D1.160.00_2 D0D1.160.00_0 D0D1.160.00_1 E1D1.160.00_0" intLanes=":D1_5_0 :D1_11_0 :D1_11_1 :D1_18_0"/>
    <junction id=":D1_22_0" type="internal" x="805.74" y="399.29" incLanes=":D1_8_0 C1D1.160.00_0 C1D1.160.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_14_0 :D1_15_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_23_0" type="internal" x="810.80" y="399.20" incLanes=":D1_9_0 C1D1.160.00_0 C1D1.160.00_1 D0D1.160.00_0 D2D1.160.00_2" intLanes=":D1_3_0 :D1_10_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_24_0" type="internal" x="799.29" y="394.26" incLanes=":D1_13_0 D2D1.160.00_0 D2D1.160.00_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_6_0 :D1_6_1 :D1_8_0 :D1_16_0 :D1_16_1 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_25_0" type="internal" x="799.20" y="389.20" incLanes=":D1_14_0 C1D1.160.00_0 D2D1.160.00_0 D2D1.160.00_1 E1D1.160.00_2" intLanes=":D1_1_0 :D1_1_1 :D1_8_0 :D1_15_0"/>
    <junction id=":D1_26_0" type="internal" x="794.26" y="400.71" incLanes=":D1_18_0 E1D1.160.00_0 E1D1.160.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_11_0 :D1_11_1 :D1_13_0"/>
    <junction id=":D1_27_0" type="internal" x="789.20" y="400.80" incLanes=":D1_19_0 D0D1.160.00_2 D2D1.160.00_0 E1D1.160.00_0 E1D1.160.00_1" intLanes=":D1_0_0 :D1_6_0 :D1_6_1 :D1_13_0"/>
    <junction id=":D2_20_0" type="internal" x="800.71" y="605.74" incLanes=":D2_3_0 D1D2.160.00_0 D1D2.160.00_1" intLanes=":D2_6_0 :D2_6_1 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_16_0 :D2_16_1 :D2_18_0"/>
    <junction id=":D2_21_0" type="internal" x="800.80" y="610.80" incLanes=":D2_4_0 C2D2.160.00_2 D1D2.160.00_0 D1D2.160.00_1 E2D2.160.00_0" intLanes=":D2_5_0 :D2_11_0 :D2_11_1 :D2_18_0"/>
    <junction id=":D2_22_0" type="internal" x="805.74" y="599.29" incLanes=":D2_8_0 C2D2.160.00_0 C2D2.160.00_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_11_0 :D2_11_1 :D2_13_0 :D2_14_0 :D2_15_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_23_0" type="internal" x="810.80" y="599.20" incLanes=":D2_9_0 C2D2.160.00_0 C2D2.160.00_1 D1D2.160.00_0 D3D2.160.00_2" intLanes=":D2_3_0 :D2_10_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_24_0" type="internal" x="799.29" y="594.26" incLanes=":D2_13_0 D3D2.160.00_0 D3D2.160.00_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_6_0 :D2_6_1 :D2_8_0 :D2_16_0 :D2_16_1 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_25_0" type="internal" x="799.20" y="589.20" incLanes=":D2_14_0 C2D2.160.00_0 D3D2.160.00_0 D3D2.160.00_1 E2D2.160.00_2" intLanes=":D2_1_0 :D2_1_1 :D2_8_0 :D2_15_0"/>
    <junction id=":D2_26_0" type="internal" x="794.26" y="600.71" incLanes=":D2_18_0 E2D2.160.00_0 E2D2.160.00_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_11_0 :D2_11_1 :D2_13_0"/>
    <junction id=":D2_27_0" type="internal" x="789.20" y="600.80" incLanes=":D2_19_0 D1D2.160.00_2 D3D2.160.00_0 E2D2.160.00_0 E2D2.160.00_1" intLanes=":D2_0_0 :D2_6_0 :D2_6_1 :D2_13_0"/>
    <junction id=":D3_20_0" type="internal" x="800.71" y="805.74" incLanes=":D3_3_0 D2D3.160.00_0 D2D3.160.00_1" intLanes=":D3_6_0 :D3_6_1 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_16_0 :D3_16_1 :D3_18_0"/>
    <junction id=":D3_21_0" type="internal" x="800.80" y="810.80" incLanes=":D3_4_0 C3D3.160.00_2 D2D3.160.00_0 D2D3.160.00_1 E3D3.160.00_0" intLanes=":D3_5_0 :D3_11_0 :D3_11_1 :D3_18_0"/>
    <junction id=":D3_22_0" type="internal" x="805.74" y="799.29" incLanes=":D3_8_0 C3D3.160.00_0 C3D3.160.00_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_11_0 :D3_11_1 :D3_13_0 :D3_14_0 :D3_15_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_23_0" type="internal" x="810.80" y="799.20" incLanes=":D3_9_0 C3D3.160.00_0 C3D3.160.00_1 D2D3.160.00_0 D4D3.160.00_2" intLanes=":D3_3_0 :D3_10_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_24_0" type="internal" x="799.29" y="794.26" incLanes=":D3_13_0 D4D3.160.00_0 D4D3.160.00_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_6_0 :D3_6_1 :D3_8_0 :D3_16_0 :D3_16_1 :D3_18_0 :D3_19_0"/>
    <junction id=":D3_25_0" type="internal" x="799.20" y="789.20" incLanes=":D3_14_0 C3D3.160.00_0 D4D3.160.00_0 D4D3.160.00_1 E3D3.160.00_2" intLanes=":D3_1_0 :D3_1_1 :D3_8_0 :D3_15_0"/>
    <junction id=":D3_26_0" type="internal" x="794.26" y="800.71" incLanes=":D3_18_0 E3D3.160.00_0 E3D3.160.00_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_11_0 :D3_11_1 :D3_13_0"/>
    <junction id=":D3_27_0" type="internal" x="789.20" y="800.80" incLanes=":D3_19_0 D2D3.160.00_2 D4D3.160.00_0 E3D3.160.00_0 E3D3.160.00_1" intLanes=":D3_0_0 :D3_6_0 :D3_6_1 :D3_13_0"/>
    <junction id=":D4_20_0" type="internal" x="800.71" y="1005.74" incLanes=":D4_3_0 D3D4.160.00_0 D3D4.160.00_1" intLanes=":D4_6_0 :D4_6_1 :D4_8_0 :D4_9_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_16_0 :D4_16_1 :D4_18_0"/>
    <junction id=":D4_21_0" type="internal" x="800.80" y="1010.80" incLanes=":D4_4_0 C4D4.160.00_2 D3D4.160.00_0 D3D4.160.00_1 E4D4.160.00_0" intLanes=":D4_5_0 :D4_11_0 :D4_11_1 :D4_18_0"/>
    <junction id=":D4_22_0" type="internal" x="805.74" y="999.29" incLanes=":D4_8_0 C4D4.160.00_0 C4D4.160.00_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_11_0 :D4_11_1 :D4_13_0 :D4_14_0 :D4_15_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_23_0" type="internal" x="810.80" y="999.20" incLanes=":D4_9_0 C4D4.160.00_0 C4D4.160.00_1 D3D4.160.00_0 top3D4.160.00_2" intLanes=":D4_3_0 :D4_10_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_24_0" type="internal" x="799.29" y="994.26" incLanes=":D4_13_0 top3D4.160.00_0 top3D4.160.00_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_6_0 :D4_6_1 :D4_8_0 :D4_16_0 :D4_16_1 :D4_18_0 :D4_19_0"/>
    <junction id=":D4_25_0" type="internal" x="799.20" y="989.20" incLanes=":D4_14_0 C4D4.160.00_0 E4D4.160.00_2 top3D4.160.00_0 top3D4.160.00_1" intLanes=":D4_1_0 :D4_1_1 :D4_8_0 :D4_15_0"/>
    <junction id=":D4_26_0" type="internal" x="794.26" y="1000.71" incLanes=":D4_18_0 E4D4.160.00_0 E4D4.160.00_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_11_0 :D4_11_1 :D4_13_0"/>
    <junction id=":D4_27_0" type="internal" x="789.20" y="1000.80" incLanes=":D4_19_0 D3D4.160.00_2 E4D4.160.00_0 E4D4.160.00_1 top3D4.160.00_0" intLanes=":D4_0_0 :D4_6_0 :D4_6_1 :D4_13_0"/>
    <junction id=":E0_20_0" type="internal" x="1000.71" y="205.74" incLanes=":E0_3_0 bottom4E0.160.00_0 bottom4E0.160.00_1" intLanes=":E0_6_0 :E0_6_1 :E0_8_0 :E0_9_0 :E0_10_0 :E0_11_0 :E0_11_1 :E0_16_0 :E0_16_1 :E0_18_0"/>
    <junction id=":E0_21_0" type="internal" x="1000.80" y="210.80" incLanes=":E0_4_0 D0E0.160.00_2 bottom4E0.160.00_0 bottom4E0.160.00_1 right0E0.160.00_0" intLanes=":E0_5_0 :E0_11_0 :E0_11_1 :E0_18_0"/>
    <junction id=":E0_22_0" type="internal" x="1005.74" y="199.29" incLanes=":E0_8_0 D0E0.160.00_0 D0E0.160.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_11_0 :E0_11_1 :E0_13_0 :E0_14_0 :E0_15_0 :E0_16_0 :E0_16_1"/>
    <junction id=":E0_23_0" type="internal" x="1010.80" y="199.20" incLanes=":E0_9_0 D0E0.160.00_0 D0E0.160.00_1 E1E0.160.00_2 bottom4E0.160.00_0" intLanes=":E0_3_0 :E0_10_0 :E0_16_0 :E0_16_1"/>
    <junction id=":E0_24_0" type="internal" x="999.29" y="194.26" incLanes=":E0_13_0 E1E0.160.00_0 E1E0.160.00_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_6_0 :E0_6_1 :E0_8_0 :E0_16_0 :E0_16_1 :E0_18_0 :E0_19_0"/>
    <junction id=":E0_25_0" type="internal" x="999.20" y="189.20" incLanes=":E0_14_0 D0E0.160.00_0 E1E0.160.00_0 E1E0.160.00_1 right0E0.160.00_2" intLanes=":E0_1_0 :E0_1_1 :E0_8_0 :E0_15_0"/>
    <junction id=":E0_26_0" type="internal" x="994.26" y="200.71" incLanes=":E0_18_0 right0E0.160.00_0 right0E0.160.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_6_0 :E0_6_1 :E0_11_0 :E0_11_1 :E0_13_0"/>
    <junction id=":E0_27_0" type="internal" x="989.20" y="200.80" incLanes=":E0_19_0 E1E0.160.00_0 bottom4E0.160.00_2 right0E0.160.00_0 right0E0.160.00_1" intLanes=":E0_0_0 :E0_6_0 :E0_6_1 :E0_13_0"/>
    <junction id=":E1_20_0" type="internal" x="1000.71" y="405.74" incLanes=":E1_3_0 E0E1.160.00_0 E0E1.160.00_1" intLanes=":E1_6_0 :E1_6_1 :E1_8_0 :E1_9_0 :E1_10_0 :E1_11_0 :E1_11_1 :E1_16_0 :E1_16_1 :E1_18_0"/>
    <junction id=":E1_21_0" type="internal" x="1000.80" y="410.80" incLanes=":E1_4_0 D1E1.160.00_2 E0E1.160.00_0 E0E1.160.00_1 right1E1.160.00_0" intLanes=":E1_5_0 :E1_11_0 :E1_11_1 :E1_18_0"/>
    <junction id=":E1_22_0" type="internal" x="1005.74" y="399.29" incLanes=":E1_8_0 D1E1.160.00_0 D1E1.160.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_11_0 :E1_11_1 :E1_13_0 :E1_14_0 :E1_15_0 :E1_16_0 :E1_16_1"/>
    <junction id=":E1_23_0" type="internal" x="1010.80" y="399.20" incLanes=":E1_9_0 D1E1.160.00_0 D1E1.160.00_1 E0E1.160.00_0 E2E1.160.00_2" intLanes=":E1_3_0 :E1_10_0 :E1_16_0 :E1_16_1"/>
    <junction id=":E1_24_0" type="internal" x="999.29" y="394.26" incLanes=":E1_13_0 E2E1.160.00_0 E2E1.160.00_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_6_0 :E1_6_1 :E1_8_0 :E1_16_0 :E1_16_1 :E1_18_0 :E1_19_0"/>
    <junction id=":E1_25_0" type="internal" x="999.20" y="389.20" incLanes=":E1_14_0 D1E1.160.00_0 E2E1.160.00_0 E2E1.160.00_1 right1E1.160.00_2" intLanes=":E1_1_0 :E1_1_1 :E1_8_0 :E1_15_0"/>
    <junction id=":E1_26_0" type="internal" x="994.26" y="400.71" incLanes=":E1_18_0 right1E1.160.00_0 right1E1.160.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_6_0 :E1_6_1 :E1_11_0 :E1_11_1 :E1_13_0"/>
    <junction id=":E1_27_0" type="internal" x="989.20" y="400.80" incLanes=":E1_19_0 E0E1.160.00_2 E2E1.160.00_0 right1E1.160.00_0 right1E1.160.00_1" intLanes=":E1_0_0 :E1_6_0 :E1_6_1 :E1_13_0"/>
    <junction id=":E2_20_0" type="internal" x="1000.71" y="605.74" incLanes=":E2_3_0 E1E2.160.00_0 E1E2.160.00_1" intLanes=":E2_6_0 :E2_6_1 :E2_8_0 :E2_9_0 :E2_10_0 :E2_11_0 :E2_11_1 :E2_16_0 :E2_16_1 :E2_18_0"/>
    <junction id=":E2_21_0" type="internal" x="1000.80" y="610.80" incLanes=":E2_4_0 D2E2.160.00_2 E1E2.160.00_0 E1E2.160.00_1 right2E2.160.00_0" intLanes=":E2_5_0 :E2_11_0 :E2_11_1 :E2_18_0"/>
    <junction id=":E2_22_0" type="internal" x="1005.74" y="599.29" incLanes=":E2_8_0 D2E2.160.00_0 D2E2.160.00_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_11_0 :E2_11_1 :E2_13_0 :E2_14_0 :E2_15_0 :E2_16_0 :E2_16_1"/>
    <junction id=":E2_23_0" type="internal" x="1010.80" y="599.20" incLanes=":E2_9_0 D2E2.160.00_0 D2E2.160.00_1 E1E2.160.00_0 E3E2.160.00_2" intLanes=":E2_3_0 :E2_10_0 :E2_16_0 :E2_16_1"/>
    <junction id=":E2_24_0" type="internal" x="999.29" y="594.26" incLanes=":E2_13_0 E3E2.160.00_0 E3E2.160.00_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_6_0 :E2_6_1 :E2_8_0 :E2_16_0 :E2_16_1 :E2_18_0 :E2_19_0"/>
    <junction id=":E2_25_0" type="internal" x="999.20" y="589.20" incLanes=":E2_14_0 D2E2.160.00_0 E3E2.160.00_0 E3E2.160.00_1 right2E2.160.00_2" intLanes=":E2_1_0 :E2_1_1 :E2_8_0 :E2_15_0"/>
    <junction id=":E2_26_0" type="internal" x="994.26" y="600.71" incLanes=":E2_18_0 right2E2.160.00_0 right2E2.160.00_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_6_0 :E2_6_1 :E2_11_0 :E2_11_1 :E2_13_0"/>
    <junction id=":E2_27_0" type="internal" x="989.20" y="600.80" incLanes=":E2_19_0 E1E2.160.00_2 E3E2.160.00_0 right2E2.160.00_0 right2E2.160.00_1" intLanes=":E2_0_0 :E2_6_0 :E2_6_1 :E2_13_0"/>
    <junction id=":E3_20_0" type="internal" x="1000.71" y="805.74" incLanes=":E3_3_0 E2E3.160.00_0 E2E3.160.00_1" intLanes=":E3_6_0 :E3_6_1 :E3_8_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_16_0 :E3_16_1 :E3_18_0"/>
    <junction id=":E3_21_0" type="internal" x="1000.80" y="810.80" incLanes=":E3_4_0 D3E3.160.00_2 E2E3.160.00_0 E2E3.160.00_1 right3E3.160.00_0" intLanes=":E3_5_0 :E3_11_0 :E3_11_1 :E3_18_0"/>
    <junction id=":E3_22_0" type="internal" x="1005.74" y="799.29" incLanes=":E3_8_0 D3E3.160.00_0 D3E3.160.00_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_11_0 :E3_11_1 :E3_13_0 :E3_14_0 :E3_15_0 :E3_16_0 :E3_16_1"/>
    <junction id=":E3_23_0" type="internal" x="1010.80" y="799.20" incLanes=":E3_9_0 D3E3.160.00_0 D3E3.160.00_1 E2E3.160.00_0 E4E3.160.00_2" intLanes=":E3_3_0 :E3_10_0 :E3_16_0 :E3_16_1"/>
    <junction id=":E3_24_0" type="internal" x="999.29" y="794.26" incLanes=":E3_13_0 E4E3.160.00_0 E4E3.160.00_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_6_0 :E3_6_1 :E3_8_0 :E3_16_0 :E3_16_1 :E3_18_0 :E3_19_0"/>
    <junction id=":E3_25_0" type="internal" x="999.20" y="789.20" incLanes=":E3_14_0 D3E3.160.00_0 E4E3.160.00_0 E4E3.160.00_1 right3E3.160.00_2" intLanes=":E3_1_0 :E3_1_1 :E3_8_0 :E3_15_0"/>
    <junction id=":E3_26_0" type="internal" x="994.26" y="800.71" incLanes=":E3_18_0 right3E3.160.00_0 right3E3.160.00_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_6_0 :E3_6_1 :E3_11_0 :E3_11_1 :E3_13_0"/>
    <junction id=":E3_27_0" type="internal" x="989.20" y="800.80" incLanes=":E3_19_0 E2E3.160.00_2 E4E3.160.00_0 right3E3.160.00_0 right3E3.160.00_1" intLanes=":E3_0_0 :E3_6_0 :E3_6_1 :E3_13_0"/>
    <junction id=":E4_20_0" type="internal" x="1000.71" y="1005.74" incLanes=":E4_3_0 E3E4.160.00_0 E3E4.160.00_1" intLanes=":E4_6_0 :E4_6_1 :E4_8_0 :E4_9_0 :E4_10_0 :E4_11_0 :E4_11_1 :E4_16_0 :E4_16_1 :E4_18_0"/>
    <junction id=":E4_21_0" type="internal" x="1000.80" y="1010.80" incLanes=":E4_4_0 D4E4.160.00_2 E3E4.160.00_0 E3E4.160.00_1 right4E4.160.00_0" intLanes=":E4_5_0 :E4_11_0 :E4_11_1 :E4_18_0"/>
    <junction id=":E4_22_0" type="internal" x="1005.74" y="999.29" incLanes=":E4_8_0 D4E4.160.00_0 D4E4.160.00_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_11_0 :E4_11_1 :E4_13_0 :E4_14_0 :E4_15_0 :E4_16_0 :E4_16_1"/>
    <junction id=":E4_23_0" type="internal" x="1010.80" y="999.20" incLanes=":E4_9_0 D4E4.160.00_0 D4E4.160.00_1 E3E4.160.00_0 top4E4.160.00_2" intLanes=":E4_3_0 :E4_10_0 :E4_16_0 :E4_16_1"/>
    <junction id=":E4_24_0" type="internal" x="999.29" y="994.26" incLanes=":E4_13_0 top4E4.160.00_0 top4E4.160.00_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_6_0 :E4_6_1 :E4_8_0 :E4_16_0 :E4_16_1 :E4_18_0 :E4_19_0"/>
    <junction id=":E4_25_0" type="internal" x="999.20" y="989.20" incLanes=":E4_14_0 D4E4.160.00_0 right4E4.160.00_2 top4E4.160.00_0 top4E4.160.00_1" intLanes=":E4_1_0 :E4_1_1 :E4_8_0 :E4_15_0"/>
    <junction id=":E4_26_0" type="internal" x="994.26" y="1000.71" incLanes=":E4_18_0 right4E4.160.00_0 right4E4.160.00_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_6_0 :E4_6_1 :E4_11_0 :E4_11_1 :E4_13_0"/>
    <junction id=":E4_27_0" type="internal" x="989.20" y="1000.80" incLanes=":E4_19_0 E3E4.160.00_2 right4E4.160.00_0 right4E4.160.00_1 top4E4.160.00_0" intLanes=":E4_0_0 :E4_6_0 :E4_6_1 :E4_13_0"/>

    <connection from="A0A1" to="A0A1.160.00" fromLane="0" toLane="0" via=":A0A1.160.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.160.00" fromLane="1" toLane="1" via=":A0A1.160.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.160.00" fromLane="1" toLane="2" via=":A0A1.160.00_0_2" dir="s" state="M"/>
    <connection from="A0A1.160.00" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="O"/>
    <connection from="A0A1.160.00" to="A1A2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="s" state="O"/>
    <connection from="A0A1.160.00" to="A1A2" fromLane="1" toLane="1" via=":A1_11_1" tl="A1" linkIndex="12" dir="s" state="O"/>
    <connection from="A0A1.160.00" to="A1left1" fromLane="2" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="l" state="o"/>
    <connection from="A0A1.160.00" to="A1A0" fromLane="2" toLane="1" via=":A1_14_0" tl="A1" linkIndex="14" dir="t" state="o"/>
    <connection from="A0B0" to="A0B0.160.00" fromLane="0" toLane="0" via=":A0B0.160.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.160.00" fromLane="1" toLane="1" via=":A0B0.160.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.160.00" fromLane="1" toLane="2" via=":A0B0.160.00_0_2" dir="s" state="M"/>
    <connection from="A0B0.160.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_15_0" tl="B0" linkIndex="15" dir="r" state="o"/>
    <connection from="A0B0.160.00" to="B0C0" fromLane="0" toLane="0" via=":B0_16_0" tl="B0" linkIndex="16" dir="s" state="o"/>
    <connection from="A0B0.160.00" to="B0C0" fromLane="1" toLane="1" via=":B0_16_1" tl="B0" linkIndex="17" dir="s" state="o"/>
    <connection from="A0B0.160.00" to="B0B1" fromLane="2" toLane="1" via=":B0_18_0" tl="B0" linkIndex="18" dir="l" state="o"/>
    <connection from="A0B0.160.00" to="B0A0" fromLane="2" toLane="1" via=":B0_19_0" tl="B0" linkIndex="19" dir="t" state="o"/>
    <connection from="A0bottom0" to="bottom0A0" fromLane="1" toLane="1" via=":bottom0_0_0" dir="t" state="M"/>
    <connection from="A0left0" to="left0A0" fromLane="1" toLane="1" via=":left0_0_0" dir="t" state="M"/>
    <connection from="A1A0" to="A1A0.160.00" fromLane="0" toLane="0" via=":A1A0.160.00_0_0" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.160.00" fromLane="1" toLane="1" via=":A1A0.160.00_0_1" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.160.00" fromLane="1" toLane="2" via=":A1A0.160.00_0_2" dir="s" state="M"/>
    <connection from="A1A0.160.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0.160.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0.160.00" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0.160.00" to="A0B0" fromLane="2" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A0.160.00" to="A0A1" fromLane="2" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="t" state="o"/>
    <connection from="A1A2" to="A1A2.160.00" fromLane="0" toLane="0" via=":A1A2.160.00_0_0" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.160.00" fromLane="1" toLane="1" via=":A1A2.160.00_0_1" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.160.00" fromLane="1" toLane="2" via=":A1A2.160.00_0_2" dir="s" state="M"/>
    <connection from="A1A2.160.00" to="A2B2" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="r" state="O"/>
    <connection from="A1A2.160.00" to="A2A3" fromLane="0" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="s" state="O"/>
    <connection from="A1A2.160.00" to="A2A3" fromLane="1" toLane="1" via=":A2_11_1" tl="A2" linkIndex="12" dir="s" state="O"/>
    <connection from="A1A2.160.00" to="A2left2" fromLane="2" toLane="1" via=":A2_13_0" tl="A2" linkIndex="13" dir="l" state="o"/>
    <connection from="A1A2.160.00" to="A2A1" fromLane="2" toLane="1" via=":A2_14_0" tl="A2" linkIndex="14" dir="t" state="o"/>
    <connection from="A1B1" to="A1B1.160.00" fromLane="0" toLane="0" via=":A1B1.160.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.160.00" fromLane="1" toLane="1" via=":A1B1.160.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.160.00" fromLane="1" toLane="2" via=":A1B1.160.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.160.00" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="r" state="o"/>
    <connection from="A1B1.160.00" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" tl="B1" linkIndex="16" dir="s" state="o"/>
    <connection from="A1B1.160.00" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" tl="B1" linkIndex="17" dir="s" state="o"/>
    <connection from="A1B1.160.00" to="B1B2" fromLane="2" toLane="1" via=":B1_18_0" tl="B1" linkIndex="18" dir="l" state="o"/>
    <connection from="A1B1.160.00" to="B1A1" fromLane="2" toLane="1" via=":B1_19_0" tl="B1" linkIndex="19" dir="t" state="o"/>
    <connection from="A1left1" to="left1A1" fromLane="1" toLane="1" via=":left1_0_0" dir="t" state="M"/>
    <connection from="A2A1" to="A2A1.160.00" fromLane="0" toLane="0" via=":A2A1.160.00_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.160.00" fromLane="1" toLane="1" via=":A2A1.160.00_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.160.00" fromLane="1" toLane="2" via=":A2A1.160.00_0_2" dir="s" state="M"/>
    <connection from="A2A1.160.00" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1.160.00" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1.160.00" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1.160.00" to="A1B1" fromLane="2" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A1.160.00" to="A1A2" fromLane="2" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="t" state="o"/>
    <connection from="A2A3" to="A2A3.160.00" fromLane="0" toLane="0" via=":A2A3.160.00_0_0" dir="s" state="M"/>
    <connection from="A2A3" to="A2A3.160.00" fromLane="1" toLane="1" via=":A2A3.160.00_0_1" dir="s" state="M"/>
    <connection from="A2A3" to="A2A3.160.00" fromLane="1" toLane="2" via=":A2A3.160.00_0_2" dir="s" state="M"/>
    <connection from="A2A3.160.00" to="A3B3" fromLane="0" toLane="0" via=":A3_10_0" tl="A3" linkIndex="10" dir="r" state="O"/>
    <connection from="A2A3.160.00" to="A3A4" fromLane="0" toLane="0" via=":A3_11_0" tl="A3" linkIndex="11" dir="s" state="O"/>
    <connection from="A2A3.160.00" to="A3A4" fromLane="1" toLane="1" via=":A3_11_1" tl="A3" linkIndex="12" dir="s" state="O"/>
    <connection from="A2A3.160.00" to="A3left3" fromLane="2" toLane="1" via=":A3_13_0" tl="A3" linkIndex="13" dir="l" state="o"/>
    <connection from="A2A3.160.00" to="A3A2" fromLane="2" toLane="1" via=":A3_14_0" tl="A3" linkIndex="14" dir="t" state="o"/>
    <connection from="A2B2" to="A2B2.160.00" fromLane="0" toLane="0" via=":A2B2.160.00_0_0" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.160.00" fromLane="1" toLane="1" via=":A2B2.160.00_0_1" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.160.00" fromLane="1" toLane="2" via=":A2B2.160.00_0_2" dir="s" state="M"/>
    <connection from="A2B2.160.00" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" tl="B2" linkIndex="15" dir="r" state="o"/>
    <connection from="A2B2.160.00" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" tl="B2" linkIndex="16" dir="s" state="o"/>
    <connection from="A2B2.160.00" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" tl="B2" linkIndex="17" dir="s" state="o"/>
    <connection from="A2B2.160.00" to="B2B3" fromLane="2" toLane="1" via=":B2_18_0" tl="B2" linkIndex="18" dir="l" state="o"/>
    <connection from="A2B2.160.00" to="B2A2" fromLane="2" toLane="1" via=":B2_19_0" tl="B2" linkIndex="19" dir="t" state="o"/>
    <connection from="A2left2" to="left2A2" fromLane="1" toLane="1" via=":left2_0_0" dir="t" state="M"/>
    <connection from="A3A2" to="A3A2.160.00" fromLane="0" toLane="0" via=":A3A2.160.00_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.160.00" fromLane="1" toLane="1" via=":A3A2.160.00_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.160.00" fromLane="1" toLane="2" via=":A3A2.160.00_0_2" dir="s" state="M"/>
    <connection from="A3A2.160.00" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2.160.00" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2.160.00" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="A3A2.160.00" to="A2B2" fromLane="2" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3A2.160.00" to="A2A3" fromLane="2" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="t" state="o"/>
    <connection from="A3A4" to="A3A4.160.00" fromLane="0" toLane="0" via=":A3A4.160.00_0_0" dir="s" state="M"/>
    <connection from="A3A4" to="A3A4.160.00" fromLane="1" toLane="1" via=":A3A4.160.00_0_1" dir="s" state="M"/>
    <connection from="A3A4" to="A3A4.160.00" fromLane="1" toLane="2" via=":A3A4.160.00_0_2" dir="s" state="M"/>
    <connection from="A3A4.160.00" to="A4B4" fromLane="0" toLane="0" via=":A4_10_0" tl="A4" linkIndex="10" dir="r" state="O"/>
    <connection from="A3A4.160.00" to="A4top0" fromLane="0" toLane="0" via=":A4_11_0" tl="A4" linkIndex="11" dir="s" state="O"/>
    <connection from="A3A4.160.00" to="A4top0" fromLane="1" toLane="1" via=":A4_11_1" tl="A4" linkIndex="12" dir="s" state="O"/>
    <connection from="A3A4.160.00" to="A4left4" fromLane="2" toLane="1" via=":A4_13_0" tl="A4" linkIndex="13" dir="l" state="o"/>
    <connection from="A3A4.160.00" to="A4A3" fromLane="2" toLane="1" via=":A4_14_0" tl="A4" linkIndex="14" dir="t" state="o"/>
    <connection from="A3B3" to="A3B3.160.00" fromLane="0" toLane="0" via=":A3B3.160.00_0_0" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.160.00" fromLane="1" toLane="1" via=":A3B3.160.00_0_1" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.160.00" fromLane="1" toLane="2" via=":A3B3.160.00_0_2" dir="s" state="M"/>
    <connection from="A3B3.160.00" to="B3B2" fromLane="0" toLane="0" via=":B3_15_0" tl="B3" linkIndex="15" dir="r" state="o"/>
    <connection from="A3B3.160.00" to="B3C3" fromLane="0" toLane="0" via=":B3_16_0" tl="B3" linkIndex="16" dir="s" state="o"/>
    <connection from="A3B3.160.00" to="B3C3" fromLane="1" toLane="1" via=":B3_16_1" tl="B3" linkIndex="17" dir="s" state="o"/>
    <connection from="A3B3.160.00" to="B3B4" fromLane="2" toLane="1" via=":B3_18_0" tl="B3" linkIndex="18" dir="l" state="o"/>
    <connection from="A3B3.160.00" to="B3A3" fromLane="2" toLane="1" via=":B3_19_0" tl="B3" linkIndex="19" dir="t" state="o"/>
    <connection from="A3left3" to="left3A3" fromLane="1" toLane="1" via=":left3_0_0" dir="t" state="M"/>
    <connection from="A4A3" to="A4A3.160.00" fromLane="0" toLane="0" via=":A4A3.160.00_0_0" dir="s" state="M"/>
    <connection from="A4A3" to="A4A3.160.00" fromLane="1" toLane="1" via=":A4A3.160.00_0_1" dir="s" state="M"/>
    <connection from="A4A3" to="A4A3.160.00" fromLane="1" toLane="2" via=":A4A3.160.00_0_2" dir="s" state="M"/>
    <connection from="A4A3.160.00" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="A4A3.160.00" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3.160.00" to="A3A2" fromLane="1" toLane="1" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="O"/>
    <connection from="A4A3.160.00" to="A3B3" fromLane="2" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="A4A3.160.00" to="A3A4" fromLane="2" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="t" state="o"/>
    <connection from="A4B4" to="A4B4.160.00" fromLane="0" toLane="0" via=":A4B4.160.00_0_0" dir="s" state="M"/>
    <connection from="A4B4" to="A4B4.160.00" fromLane="1" toLane="1" via=":A4B4.160.00_0_1" dir="s" state="M"/>
    <connection from="A4B4" to="A4B4.160.00" fromLane="1" toLane="2" via=":A4B4.160.00_0_2" dir="s" state="M"/>
    <connection from="A4B4.160.00" to="B4B3" fromLane="0" toLane="0" via=":B4_15_0" tl="B4" linkIndex="15" dir="r" state="o"/>
    <connection from="A4B4.160.00" to="B4C4" fromLane="0" toLane="0" via=":B4_16_0" tl="B4" linkIndex="16" dir="s" state="o"/>
    <connection from="A4B4.160.00" to="B4C4" fromLane="1" toLane="1" via=":B4_16_1" tl="B4" linkIndex="17" dir="s" state="o"/>
    <connection from="A4B4.160.00" to="B4top1" fromLane="2" toLane="1" via=":B4_18_0" tl="B4" linkIndex="18" dir="l" state="o"/>
    <connection from="A4B4.160.00" to="B4A4" fromLane="2" toLane="1" via=":B4_19_0" tl="B4" linkIndex="19" dir="t" state="o"/>
    <connection from="A4left4" to="left4A4" fromLane="1" toLane="1" via=":left4_0_0" dir="t" state="M"/>
    <connection from="A4top0" to="top0A4" fromLane="1" toLane="1" via=":top0_0_0" dir="t" state="M"/>
    <connection from="B0A0" to="B0A0.160.00" fromLane="0" toLane="0" via=":B0A0.160.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.160.00" fromLane="1" toLane="1" via=":B0A0.160.00_0_1" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.160.00" fromLane="1" toLane="2" via=":B0A0.160.00_0_2" dir="s" state="M"/>
    <connection from="B0A0.160.00" to="A0A1" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="r" state="o"/>
    <connection from="B0A0.160.00" to="A0left0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0.160.00" to="A0left0" fromLane="1" toLane="1" via=":A0_6_1" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="B0A0.160.00" to="A0bottom0" fromLane="2" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="B0A0.160.00" to="A0B0" fromLane="2" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="t" state="o"/>
    <connection from="B0B1" to="B0B1.160.00" fromLane="0" toLane="0" via=":B0B1.160.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.160.00" fromLane="1" toLane="1" via=":B0B1.160.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.160.00" fromLane="1" toLane="2" via=":B0B1.160.00_0_2" dir="s" state="M"/>
    <connection from="B0B1.160.00" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="r" state="O"/>
    <connection from="B0B1.160.00" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="s" state="O"/>
    <connection from="B0B1.160.00" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" tl="B1" linkIndex="12" dir="s" state="O"/>
    <connection from="B0B1.160.00" to="B1A1" fromLane="2" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="B0B1.160.00" to="B1B0" fromLane="2" toLane="1" via=":B1_14_0" tl="B1" linkIndex="14" dir="t" state="o"/>
    <connection from="B0C0" to="B0C0.160.00" fromLane="0" toLane="0" via=":B0C0.160.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.160.00" fromLane="1" toLane="1" via=":B0C0.160.00_0_1" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.160.00" fromLane="1" toLane="2" via=":B0C0.160.00_0_2" dir="s" state="M"/>
    <connection from="B0C0.160.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_15_0" tl="C0" linkIndex="15" dir="r" state="o"/>
    <connection from="B0C0.160.00" to="C0D0" fromLane="0" toLane="0" via=":C0_16_0" tl="C0" linkIndex="16" dir="s" state="o"/>
    <connection from="B0C0.160.00" to="C0D0" fromLane="1" toLane="1" via=":C0_16_1" tl="C0" linkIndex="17" dir="s" state="o"/>
    <connection from="B0C0.160.00" to="C0C1" fromLane="2" toLane="1" via=":C0_18_0" tl="C0" linkIndex="18" dir="l" state="o"/>
    <connection from="B0C0.160.00" to="C0B0" fromLane="2" toLane="1" via=":C0_19_0" tl="C0" linkIndex="19" dir="t" state="o"/>
    <connection from="B0bottom1" to="bottom1B0" fromLane="1" toLane="1" via=":bottom1_0_0" dir="t" state="M"/>
    <connection from="B1A1" to="B1A1.160.00" fromLane="0" toLane="0" via=":B1A1.160.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.160.00" fromLane="1" toLane="1" via=":B1A1.160.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.160.00" fromLane="1" toLane="2" via=":B1A1.160.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.160.00" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1.160.00" to="A1left1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1.160.00" to="A1left1" fromLane="1" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1A1.160.00" to="A1A0" fromLane="2" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1.160.00" to="A1B1" fromLane="2" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="t" state="o"/>
    <connection from="B1B0" to="B1B0.160.00" fromLane="0" toLane="0" via=":B1B0.160.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.160.00" fromLane="1" toLane="1" via=":B1B0.160.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.160.00" fromLane="1" toLane="2" via=":B1B0.160.00_0_2" dir="s" state="M"/>
    <connection from="B1B0.160.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0.160.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0.160.00" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0.160.00" to="B0C0" fromLane="2" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0.160.00" to="B0B1" fromLane="2" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="t" state="o"/>
    <connection from="B1B2" to="B1B2.160.00" fromLane="0" toLane="0" via=":B1B2.160.00_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.160.00" fromLane="1" toLane="1" via=":B1B2.160.00_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.160.00" fromLane="1" toLane="2" via=":B1B2.160.00_0_2" dir="s" state="M"/>
    <connection from="B1B2.160.00" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="r" state="O"/>
    <connection from="B1B2.160.00" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="s" state="O"/>
    <connection from="B1B2.160.00" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" tl="B2" linkIndex="12" dir="s" state="O"/>
    <connection from="B1B2.160.00" to="B2A2" fromLane="2" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="l" state="o"/>
    <connection from="B1B2.160.00" to="B2B1" fromLane="2" toLane="1" via=":B2_14_0" tl="B2" linkIndex="14" dir="t" state="o"/>
    <connection from="B1C1" to="B1C1.160.00" fromLane="0" toLane="0" via=":B1C1.160.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.160.00" fromLane="1" toLane="1" via=":B1C1.160.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.160.00" fromLane="1" toLane="2" via=":B1C1.160.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.160.00" to="C1C0" fromLane="0" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="r" state="o"/>
    <connection from="B1C1.160.00" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" tl="C1" linkIndex="16" dir="s" state="o"/>
    <connection from="B1C1.160.00" to="C1D1" fromLane="1" toLane="1" via=":C1_16_1" tl="C1" linkIndex="17" dir="s" state="o"/>
    <connection from="B1C1.160.00" to="C1C2" fromLane="2" toLane="1" via=":C1_18_0" tl="C1" linkIndex="18" dir="l" state="o"/>
    <connection from="B1C1.160.00" to="C1B1" fromLane="2" toLane="1" via=":C1_19_0" tl="C1" linkIndex="19" dir="t" state="o"/>
    <connection from="B2A2" to="B2A2.160.00" fromLane="0" toLane="0" via=":B2A2.160.00_0_0" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.160.00" fromLane="1" toLane="1" via=":B2A2.160.00_0_1" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.160.00" fromLane="1" toLane="2" via=":B2A2.160.00_0_2" dir="s" state="M"/>
    <connection from="B2A2.160.00" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="r" state="o"/>
    <connection from="B2A2.160.00" to="A2left2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2.160.00" to="A2left2" fromLane="1" toLane="1" via=":A2_6_1" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="B2A2.160.00" to="A2A1" fromLane="2" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="B2A2.160.00" to="A2B2" fromLane="2" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="t" state="o"/>
    <connection from="B2B1" to="B2B1.160.00" fromLane="0" toLane="0" via=":B2B1.160.00_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.160.00" fromLane="1" toLane="1" via=":B2B1.160.00_0_1" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.160.00" fromLane="1" toLane="2" via=":B2B1.160.00_0_2" dir="s" state="M"/>
    <connection from="B2B1.160.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1.160.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1.160.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1.160.00" to="B1C1" fromLane="2" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1.160.00" to="B1B2" fromLane="2" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="t" state="o"/>
    <connection from="B2B3" to="B2B3.160.00" fromLane="0" toLane="0" via=":B2B3.160.00_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.160.00" fromLane="1" toLane="1" via=":B2B3.160.00_0_1" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.160.00" fromLane="1" toLane="2" via=":B2B3.160.00_0_2" dir="s" state="M"/>
    <connection from="B2B3.160.00" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="r" state="O"/>
    <connection from="B2B3.160.00" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="s" state="O"/>
    <connection from="B2B3.160.00" to="B3B4" fromLane="1" toLane="1" via=":B3_11_1" tl="B3" linkIndex="12" dir="s" state="O"/>
    <connection from="B2B3.160.00" to="B3A3" fromLane="2" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="l" state="o"/>
    <connection from="B2B3.160.00" to="B3B2" fromLane="2" toLane="1" via=":B3_14_0" tl="B3" linkIndex="14" dir="t" state="o"/>
    <connection from="B2C2" to="B2C2.160.00" fromLane="0" toLane="0" via=":B2C2.160.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.160.00" fromLane="1" toLane="1" via=":B2C2.160.00_0_1" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.160.00" fromLane="1" toLane="2" via=":B2C2.160.00_0_2" dir="s" state="M"/>
    <connection from="B2C2.160.00" to="C2C1" fromLane="0" toLane="0" via=":C2_15_0" tl="C2" linkIndex="15" dir="r" state="o"/>
    <connection from="B2C2.160.00" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" tl="C2" linkIndex="16" dir="s" state="o"/>
    <connection from="B2C2.160.00" to="C2D2" fromLane="1" toLane="1" via=":C2_16_1" tl="C2" linkIndex="17" dir="s" state="o"/>
    <connection from="B2C2.160.00" to="C2C3" fromLane="2" toLane="1" via=":C2_18_0" tl="C2" linkIndex="18" dir="l" state="o"/>
    <connection from="B2C2.160.00" to="C2B2" fromLane="2" toLane="1" via=":C2_19_0" tl="C2" linkIndex="19" dir="t" state="o"/>
    <connection from="B3A3" to="B3A3.160.00" fromLane="0" toLane="0" via=":B3A3.160.00_0_0" dir="s" state="M"/>
    <connection from="B3A3" to="B3A3.160.00" fromLane="1" toLane="1" via=":B3A3.160.00_0_1" dir="s" state="M"/>
    <connection from="B3A3" to="B3A3.160.00" fromLane="1" toLane="2" via=":B3A3.160.00_0_2" dir="s" state="M"/>
    <connection from="B3A3.160.00" to="A3A4" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="r" state="o"/>
    <connection from="B3A3.160.00" to="A3left3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3.160.00" to="A3left3" fromLane="1" toLane="1" via=":A3_6_1" tl="A3" linkIndex="7" dir="s" state="o"/>
    <connection from="B3A3.160.00" to="A3A2" fromLane="2" toLane="1" via=":A3_8_0" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="B3A3.160.00" to="A3B3" fromLane="2" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="t" state="o"/>
    <connection from="B3B2" to="B3B2.160.00" fromLane="0" toLane="0" via=":B3B2.160.00_0_0" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.160.00" fromLane="1" toLane="1" via=":B3B2.160.00_0_1" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.160.00" fromLane="1" toLane="2" via=":B3B2.160.00_0_2" dir="s" state="M"/>
    <connection from="B3B2.160.00" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2.160.00" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2.160.00" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2.160.00" to="B2C2" fromLane="2" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2.160.00" to="B2B3" fromLane="2" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="t" state="o"/>
    <connection from="B3B4" to="B3B4.160.00" fromLane="0" toLane="0" via=":B3B4.160.00_0_0" dir="s" state="M"/>
    <connection from="B3B4" to="B3B4.160.00" fromLane="1" toLane="1" via=":B3B4.160.00_0_1" dir="s" state="M"/>
    <connection from="B3B4" to="B3B4.160.00" fromLane="1" toLane="2" via=":B3B4.160.00_0_2" dir="s" state="M"/>
    <connection from="B3B4.160.00" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="r" state="O"/>
    <connection from="B3B4.160.00" to="B4top1" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="s" state="O"/>
    <connection from="B3B4.160.00" to="B4top1" fromLane="1" toLane="1" via=":B4_11_1" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="B3B4.160.00" to="B4A4" fromLane="2" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="B3B4.160.00" to="B4B3" fromLane="2" toLane="1" via=":B4_14_0" tl="B4" linkIndex="14" dir="t" state="o"/>
    <connection from="B3C3" to="B3C3.160.00" fromLane="0" toLane="0" via=":B3C3.160.00_0_0" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.160.00" fromLane="1" toLane="1" via=":B3C3.160.00_0_1" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.160.00" fromLane="1" toLane="2" via=":B3C3.160.00_0_2" dir="s" state="M"/>
    <connection from="B3C3.160.00" to="C3C2" fromLane="0" toLane="0" via=":C3_15_0" tl="C3" linkIndex="15" dir="r" state="o"/>
    <connection from="B3C3.160.00" to="C3D3" fromLane="0" toLane="0" via=":C3_16_0" tl="C3" linkIndex="16" dir="s" state="o"/>
    <connection from="B3C3.160.00" to="C3D3" fromLane="1" toLane="1" via=":C3_16_1" tl="C3" linkIndex="17" dir="s" state="o"/>
    <connection from="B3C3.160.00" to="C3C4" fromLane="2" toLane="1" via=":C3_18_0" tl="C3" linkIndex="18" dir="l" state="o"/>
    <connection from="B3C3.160.00" to="C3B3" fromLane="2" toLane="1" via=":C3_19_0" tl="C3" linkIndex="19" dir="t" state="o"/>
    <connection from="B4A4" to="B4A4.160.00" fromLane="0" toLane="0" via=":B4A4.160.00_0_0" dir="s" state="M"/>
    <connection from="B4A4" to="B4A4.160.00" fromLane="1" toLane="1" via=":B4A4.160.00_0_1" dir="s" state="M"/>
    <connection from="B4A4" to="B4A4.160.00" fromLane="1" toLane="2" via=":B4A4.160.00_0_2" dir="s" state="M"/>
    <connection from="B4A4.160.00" to="A4top0" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="r" state="o"/>
    <connection from="B4A4.160.00" to="A4left4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="s" state="o"/>
    <connection from="B4A4.160.00" to="A4left4" fromLane="1" toLane="1" via=":A4_6_1" tl="A4" linkIndex="7" dir="s" state="o"/>
    <connection from="B4A4.160.00" to="A4A3" fromLane="2" toLane="1" via=":A4_8_0" tl="A4" linkIndex="8" dir="l" state="o"/>
    <connection from="B4A4.160.00" to="A4B4" fromLane="2" toLane="1" via=":A4_9_0" tl="A4" linkIndex="9" dir="t" state="o"/>
    <connection from="B4B3" to="B4B3.160.00" fromLane="0" toLane="0" via=":B4B3.160.00_0_0" dir="s" state="M"/>
    <connection from="B4B3" to="B4B3.160.00" fromLane="1" toLane="1" via=":B4B3.160.00_0_1" dir="s" state="M"/>
    <connection from="B4B3" to="B4B3.160.00" fromLane="1" toLane="2" via=":B4B3.160.00_0_2" dir="s" state="M"/>
    <connection from="B4B3.160.00" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3.160.00" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3.160.00" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3.160.00" to="B3C3" fromLane="2" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B3.160.00" to="B3B4" fromLane="2" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="t" state="o"/>
    <connection from="B4C4" to="B4C4.160.00" fromLane="0" toLane="0" via=":B4C4.160.00_0_0" dir="s" state="M"/>
    <connection from="B4C4" to="B4C4.160.00" fromLane="1" toLane="1" via=":B4C4.160.00_0_1" dir="s" state="M"/>
    <connection from="B4C4" to="B4C4.160.00" fromLane="1" toLane="2" via=":B4C4.160.00_0_2" dir="s" state="M"/>
    <connection from="B4C4.160.00" to="C4C3" fromLane="0" toLane="0" via=":C4_15_0" tl="C4" linkIndex="15" dir="r" state="o"/>
    <connection from="B4C4.160.00" to="C4D4" fromLane="0" toLane="0" via=":C4_16_0" tl="C4" linkIndex="16" dir="s" state="o"/>
    <connection from="B4C4.160.00" to="C4D4" fromLane="1" toLane="1" via=":C4_16_1" tl="C4" linkIndex="17" dir="s" state="o"/>
    <connection from="B4C4.160.00" to="C4top2" fromLane="2" toLane="1" via=":C4_18_0" tl="C4" linkIndex="18" dir="l" state="o"/>
    <connection from="B4C4.160.00" to="C4B4" fromLane="2" toLane="1" via=":C4_19_0" tl="C4" linkIndex="19" dir="t" state="o"/>
    <connection from="B4top1" to="top1B4" fromLane="1" toLane="1" via=":top1_0_0" dir="t" state="M"/>
    <connection from="C0B0" to="C0B0.160.00" fromLane="0" toLane="0" via=":C0B0.160.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.160.00" fromLane="1" toLane="1" via=":C0B0.160.00_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.160.00" fromLane="1" toLane="2" via=":C0B0.160.00_0_2" dir="s" state="M"/>
    <connection from="C0B0.160.00" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="r" state="o"/>
    <connection from="C0B0.160.00" to="B0A0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0.160.00" to="B0A0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="C0B0.160.00" to="B0bottom1" fromLane="2" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="C0B0.160.00" to="B0C0" fromLane="2" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="t" state="o"/>
    <connection from="C0C1" to="C0C1.160.00" fromLane="0" toLane="0" via=":C0C1.160.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.160.00" fromLane="1" toLane="1" via=":C0C1.160.00_0_1" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.160.00" fromLane="1" toLane="2" via=":C0C1.160.00_0_2" dir="s" state="M"/>
    <connection from="C0C1.160.00" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="r" state="O"/>
    <connection from="C0C1.160.00" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="s" state="O"/>
    <connection from="C0C1.160.00" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" tl="C1" linkIndex="12" dir="s" state="O"/>
    <connection from="C0C1.160.00" to="C1B1" fromLane="2" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="C0C1.160.00" to="C1C0" fromLane="2" toLane="1" via=":C1_14_0" tl="C1" linkIndex="14" dir="t" state="o"/>
    <connection from="C0D0" to="C0D0.160.00" fromLane="0" toLane="0" via=":C0D0.160.00_0_0" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.160.00" fromLane="1" toLane="1" via=":C0D0.160.00_0_1" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.160.00" fromLane="1" toLane="2" via=":C0D0.160.00_0_2" dir="s" state="M"/>
    <connection from="C0D0.160.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_15_0" tl="D0" linkIndex="15" dir="r" state="o"/>
    <connection from="C0D0.160.00" to="D0E0" fromLane="0" toLane="0" via=":D0_16_0" tl="D0" linkIndex="16" dir="s" state="o"/>
    <connection from="C0D0.160.00" to="D0E0" fromLane="1" toLane="1" via=":D0_16_1" tl="D0" linkIndex="17" dir="s" state="o"/>
    <connection from="C0D0.160.00" to="D0D1" fromLane="2" toLane="1" via=":D0_18_0" tl="D0" linkIndex="18" dir="l" state="o"/>
    <connection from="C0D0.160.00" to="D0C0" fromLane="2" toLane="1" via=":D0_19_0" tl="D0" linkIndex="19" dir="t" state="o"/>
    <connection from="C0bottom2" to="bottom2C0" fromLane="1" toLane="1" via=":bottom2_0_0" dir="t" state="M"/>
    <connection from="C1B1" to="C1B1.160.00" fromLane="0" toLane="0" via=":C1B1.160.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.160.00" fromLane="1" toLane="1" via=":C1B1.160.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.160.00" fromLane="1" toLane="2" via=":C1B1.160.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.160.00" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="C1B1.160.00" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1.160.00" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="C1B1.160.00" to="B1B0" fromLane="2" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1.160.00" to="B1C1" fromLane="2" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="t" state="o"/>
    <connection from="C1C0" to="C1C0.160.00" fromLane="0" toLane="0" via=":C1C0.160.00_0_0" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.160.00" fromLane="1" toLane="1" via=":C1C0.160.00_0_1" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.160.00" fromLane="1" toLane="2" via=":C1C0.160.00_0_2" dir="s" state="M"/>
    <connection from="C1C0.160.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0.160.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0.160.00" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0.160.00" to="C0D0" fromLane="2" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C0.160.00" to="C0C1" fromLane="2" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="t" state="o"/>
    <connection from="C1C2" to="C1C2.160.00" fromLane="0" toLane="0" via=":C1C2.160.00_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.160.00" fromLane="1" toLane="1" via=":C1C2.160.00_0_1" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.160.00" fromLane="1" toLane="2" via=":C1C2.160.00_0_2" dir="s" state="M"/>
    <connection from="C1C2.160.00" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="r" state="O"/>
    <connection from="C1C2.160.00" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="s" state="O"/>
    <connection from="C1C2.160.00" to="C2C3" fromLane="1" toLane="1" via=":C2_11_1" tl="C2" linkIndex="12" dir="s" state="O"/>
    <connection from="C1C2.160.00" to="C2B2" fromLane="2" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C1C2.160.00" to="C2C1" fromLane="2" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="t" state="o"/>
    <connection from="C1D1" to="C1D1.160.00" fromLane="0" toLane="0" via=":C1D1.160.00_0_0" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.160.00" fromLane="1" toLane="1" via=":C1D1.160.00_0_1" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.160.00" fromLane="1" toLane="2" via=":C1D1.160.00_0_2" dir="s" state="M"/>
    <connection from="C1D1.160.00" to="D1D0" fromLane="0" toLane="0" via=":D1_15_0" tl="D1" linkIndex="15" dir="r" state="o"/>
    <connection from="C1D1.160.00" to="D1E1" fromLane="0" toLane="0" via=":D1_16_0" tl="D1" linkIndex="16" dir="s" state="o"/>
    <connection from="C1D1.160.00" to="D1E1" fromLane="1" toLane="1" via=":D1_16_1" tl="D1" linkIndex="17" dir="s" state="o"/>
    <connection from="C1D1.160.00" to="D1D2" fromLane="2" toLane="1" via=":D1_18_0" tl="D1" linkIndex="18" dir="l" state="o"/>
    <connection from="C1D1.160.00" to="D1C1" fromLane="2" toLane="1" via=":D1_19_0" tl="D1" linkIndex="19" dir="t" state="o"/>
    <connection from="C2B2" to="C2B2.160.00" fromLane="0" toLane="0" via=":C2B2.160.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.160.00" fromLane="1" toLane="1" via=":C2B2.160.00_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.160.00" fromLane="1" toLane="2" via=":C2B2.160.00_0_2" dir="s" state="M"/>
    <connection from="C2B2.160.00" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="C2B2.160.00" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2.160.00" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="C2B2.160.00" to="B2B1" fromLane="2" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="C2B2.160.00" to="B2C2" fromLane="2" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="t" state="o"/>
    <connection from="C2C1" to="C2C1.160.00" fromLane="0" toLane="0" via=":C2C1.160.00_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.160.00" fromLane="1" toLane="1" via=":C2C1.160.00_0_1" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.160.00" fromLane="1" toLane="2" via=":C2C1.160.00_0_2" dir="s" state="M"/>
    <connection from="C2C1.160.00" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1.160.00" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1.160.00" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1.160.00" to="C1D1" fromLane="2" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1.160.00" to="C1C2" fromLane="2" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="t" state="o"/>
    <connection from="C2C3" to="C2C3.160.00" fromLane="0" toLane="0" via=":C2C3.160.00_0_0" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.160.00" fromLane="1" toLane="1" via=":C2C3.160.00_0_1" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.160.00" fromLane="1" toLane="2" via=":C2C3.160.00_0_2" dir="s" state="M"/>
    <connection from="C2C3.160.00" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="r" state="O"/>
    <connection from="C2C3.160.00" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="s" state="O"/>
    <connection from="C2C3.160.00" to="C3C4" fromLane="1" toLane="1" via=":C3_11_1" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="C2C3.160.00" to="C3B3" fromLane="2" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="l" state="o"/>
    <connection from="C2C3.160.00" to="C3C2" fromLane="2" toLane="1" via=":C3_14_0" tl="C3" linkIndex="14" dir="t" state="o"/>
    <connection from="C2D2" to="C2D2.160.00" fromLane="0" toLane="0" via=":C2D2.160.00_0_0" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.160.00" fromLane="1" toLane="1" via=":C2D2.160.00_0_1" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.160.00" fromLane="1" toLane="2" via=":C2D2.160.00_0_2" dir="s" state="M"/>
    <connection from="C2D2.160.00" to="D2D1" fromLane="0" toLane="0" via=":D2_15_0" tl="D2" linkIndex="15" dir="r" state="o"/>
    <connection from="C2D2.160.00" to="D2E2" fromLane="0" toLane="0" via=":D2_16_0" tl="D2" linkIndex="16" dir="s" state="o"/>
    <connection from="C2D2.160.00" to="D2E2" fromLane="1" toLane="1" via=":D2_16_1" tl="D2" linkIndex="17" dir="s" state="o"/>
    <connection from="C2D2.160.00" to="D2D3" fromLane="2" toLane="1" via=":D2_18_0" tl="D2" linkIndex="18" dir="l" state="o"/>
    <connection from="C2D2.160.00" to="D2C2" fromLane="2" toLane="1" via=":D2_19_0" tl="D2" linkIndex="19" dir="t" state="o"/>
    <connection from="C3B3" to="C3B3.160.00" fromLane="0" toLane="0" via=":C3B3.160.00_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.160.00" fromLane="1" toLane="1" via=":C3B3.160.00_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.160.00" fromLane="1" toLane="2" via=":C3B3.160.00_0_2" dir="s" state="M"/>
    <connection from="C3B3.160.00" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="r" state="o"/>
    <connection from="C3B3.160.00" to="B3A3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3.160.00" to="B3A3" fromLane="1" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="C3B3.160.00" to="B3B2" fromLane="2" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="C3B3.160.00" to="B3C3" fromLane="2" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="t" state="o"/>
    <connection from="C3C2" to="C3C2.160.00" fromLane="0" toLane="0" via=":C3C2.160.00_0_0" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.160.00" fromLane="1" toLane="1" via=":C3C2.160.00_0_1" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.160.00" fromLane="1" toLane="2" via=":C3C2.160.00_0_2" dir="s" state="M"/>
    <connection from="C3C2.160.00" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2.160.00" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2.160.00" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2.160.00" to="C2D2" fromLane="2" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C2.160.00" to="C2C3" fromLane="2" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="t" state="o"/>
    <connection from="C3C4" to="C3C4.160.00" fromLane="0" toLane="0" via=":C3C4.160.00_0_0" dir="s" state="M"/>
    <connection from="C3C4" to="C3C4.160.00" fromLane="1" toLane="1" via=":C3C4.160.00_0_1" dir="s" state="M"/>
    <connection from="C3C4" to="C3C4.160.00" fromLane="1" toLane="2" via=":C3C4.160.00_0_2" dir="s" state="M"/>
    <connection from="C3C4.160.00" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="r" state="O"/>
    <connection from="C3C4.160.00" to="C4top2" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="s" state="O"/>
    <connection from="C3C4.160.00" to="C4top2" fromLane="1" toLane="1" via=":C4_11_1" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="C3C4.160.00" to="C4B4" fromLane="2" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4.160.00" to="C4C3" fromLane="2" toLane="1" via=":C4_14_0" tl="C4" linkIndex="14" dir="t" state="o"/>
    <connection from="C3D3" to="C3D3.160.00" fromLane="0" toLane="0" via=":C3D3.160.00_0_0" dir="s" state="M"/>
    <connection from="C3D3" to="C3D3.160.00" fromLane="1" toLane="1" via=":C3D3.160.00_0_1" dir="s" state="M"/>
    <connection from="C3D3" to="C3D3.160.00" fromLane="1" toLane="2" via=":C3D3.160.00_0_2" dir="s" state="M"/>
    <connection from="C3D3.160.00" to="D3D2" fromLane="0" toLane="0" via=":D3_15_0" tl="D3" linkIndex="15" dir="r" state="o"/>
    <connection from="C3D3.160.00" to="D3E3" fromLane="0" toLane="0" via=":D3_16_0" tl="D3" linkIndex="16" dir="s" state="o"/>
    <connection from="C3D3.160.00" to="D3E3" fromLane="1" toLane="1" via=":D3_16_1" tl="D3" linkIndex="17" dir="s" state="o"/>
    <connection from="C3D3.160.00" to="D3D4" fromLane="2" toLane="1" via=":D3_18_0" tl="D3" linkIndex="18" dir="l" state="o"/>
    <connection from="C3D3.160.00" to="D3C3" fromLane="2" toLane="1" via=":D3_19_0" tl="D3" linkIndex="19" dir="t" state="o"/>
    <connection from="C4B4" to="C4B4.160.00" fromLane="0" toLane="0" via=":C4B4.160.00_0_0" dir="s" state="M"/>
    <connection from="C4B4" to="C4B4.160.00" fromLane="1" toLane="1" via=":C4B4.160.00_0_1" dir="s" state="M"/>
    <connection from="C4B4" to="C4B4.160.00" fromLane="1" toLane="2" via=":C4B4.160.00_0_2" dir="s" state="M"/>
    <connection from="C4B4.160.00" to="B4top1" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="o"/>
    <connection from="C4B4.160.00" to="B4A4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4.160.00" to="B4A4" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="s" state="o"/>
    <connection from="C4B4.160.00" to="B4B3" fromLane="2" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="C4B4.160.00" to="B4C4" fromLane="2" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="t" state="o"/>
    <connection from="C4C3" to="C4C3.160.00" fromLane="0" toLane="0" via=":C4C3.160.00_0_0" dir="s" state="M"/>
    <connection from="C4C3" to="C4C3.160.00" fromLane="1" toLane="1" via=":C4C3.160.00_0_1" dir="s" state="M"/>
    <connection from="C4C3" to="C4C3.160.00" fromLane="1" toLane="2" via=":C4C3.160.00_0_2" dir="s" state="M"/>
    <connection from="C4C3.160.00" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3.160.00" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3.160.00" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3.160.00" to="C3D3" fromLane="2" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C3.160.00" to="C3C4" fromLane="2" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="t" state="o"/>
    <connection from="C4D4" to="C4D4.160.00" fromLane="0" toLane="0" via=":C4D4.160.00_0_0" dir="s" state="M"/>
    <connection from="C4D4" to="C4D4.160.00" fromLane="1" toLane="1" via=":C4D4.160.00_0_1" dir="s" state="M"/>
    <connection from="C4D4" to="C4D4.160.00" fromLane="1" toLane="2" via=":C4D4.160.00_0_2" dir="s" state="M"/>
    <connection from="C4D4.160.00" to="D4D3" fromLane="0" toLane="0" via=":D4_15_0" tl="D4" linkIndex="15" dir="r" state="o"/>
    <connection from="C4D4.160.00" to="D4E4" fromLane="0" toLane="0" via=":D4_16_0" tl="D4" linkIndex="16" dir="s" state="o"/>
    <connection from="C4D4.160.00" to="D4E4" fromLane="1" toLane="1" via=":D4_16_1" tl="D4" linkIndex="17" dir="s" state="o"/>
    <connection from="C4D4.160.00" to="D4top3" fromLane="2" toLane="1" via=":D4_18_0" tl="D4" linkIndex="18" dir="l" state="o"/>
    <connection from="C4D4.160.00" to="D4C4" fromLane="2" toLane="1" via=":D4_19_0" tl="D4" linkIndex="19" dir="t" state="o"/>
    <connection from="C4top2" to="top2C4" fromLane="1" toLane="1" via=":top2_0_0" dir="t" state="M"/>
    <connection from="D0C0" to="D0C0.160.00" fromLane="0" toLane="0" via=":D0C0.160.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.160.00" fromLane="1" toLane="1" via=":D0C0.160.00_0_1" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.160.00" fromLane="1" toLane="2" via=":D0C0.160.00_0_2" dir="s" state="M"/>
    <connection from="D0C0.160.00" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="r" state="o"/>
    <connection from="D0C0.160.00" to="C0B0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0.160.00" to="C0B0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="o"/>
    <connection from="D0C0.160.00" to="C0bottom2" fromLane="2" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="D0C0.160.00" to="C0D0" fromLane="2" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="t" state="o"/>
    <connection from="D0D1" to="D0D1.160.00" fromLane="0" toLane="0" via=":D0D1.160.00_0_0" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.160.00" fromLane="1" toLane="1" via=":D0D1.160.00_0_1" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.160.00" fromLane="1" toLane="2" via=":D0D1.160.00_0_2" dir="s" state="M"/>
    <connection from="D0D1.160.00" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="O"/>
    <connection from="D0D1.160.00" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="O"/>
    <connection from="D0D1.160.00" to="D1D2" fromLane="1" toLane="1" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="O"/>
    <connection from="D0D1.160.00" to="D1C1" fromLane="2" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="D0D1.160.00" to="D1D0" fromLane="2" toLane="1" via=":D1_14_0" tl="D1" linkIndex="14" dir="t" state="o"/>
    <connection from="D0E0" to="D0E0.160.00" fromLane="0" toLane="0" via=":D0E0.160.00_0_0" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.160.00" fromLane="1" toLane="1" via=":D0E0.160.00_0_1" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.160.00" fromLane="1" toLane="2" via=":D0E0.160.00_0_2" dir="s" state="M"/>
    <connection from="D0E0.160.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_15_0" tl="E0" linkIndex="15" dir="r" state="o"/>
    <connection from="D0E0.160.00" to="E0right0" fromLane="0" toLane="0" via=":E0_16_0" tl="E0" linkIndex="16" dir="s" state="o"/>
    <connection from="D0E0.160.00" to="E0right0" fromLane="1" toLane="1" via=":E0_16_1" tl="E0" linkIndex="17" dir="s" state="o"/>
    <connection from="D0E0.160.00" to="E0E1" fromLane="2" toLane="1" via=":E0_18_0" tl="E0" linkIndex="18" dir="l" state="o"/>
    <connection from="D0E0.160.00" to="E0D0" fromLane="2" toLane="1" via=":E0_19_0" tl="E0" linkIndex="19" dir="t" state="o"/>
    <connection from="D0bottom3" to="bottom3D0" fromLane="1" toLane="1" via=":bottom3_0_0" dir="t" state="M"/>
    <connection from="D1C1" to="D1C1.160.00" fromLane="0" toLane="0" via=":D1C1.160.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.160.00" fromLane="1" toLane="1" via=":D1C1.160.00_0_1" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.160.00" fromLane="1" toLane="2" via=":D1C1.160.00_0_2" dir="s" state="M"/>
    <connection from="D1C1.160.00" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="D1C1.160.00" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1.160.00" to="C1B1" fromLane="1" toLane="1" via=":C1_6_1" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="D1C1.160.00" to="C1C0" fromLane="2" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1.160.00" to="C1D1" fromLane="2" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="t" state="o"/>
    <connection from="D1D0" to="D1D0.160.00" fromLane="0" toLane="0" via=":D1D0.160.00_0_0" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.160.00" fromLane="1" toLane="1" via=":D1D0.160.00_0_1" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.160.00" fromLane="1" toLane="2" via=":D1D0.160.00_0_2" dir="s" state="M"/>
    <connection from="D1D0.160.00" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0.160.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0.160.00" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0.160.00" to="D0E0" fromLane="2" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D0.160.00" to="D0D1" fromLane="2" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="t" state="o"/>
    <connection from="D1D2" to="D1D2.160.00" fromLane="0" toLane="0" via=":D1D2.160.00_0_0" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.160.00" fromLane="1" toLane="1" via=":D1D2.160.00_0_1" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.160.00" fromLane="1" toLane="2" via=":D1D2.160.00_0_2" dir="s" state="M"/>
    <connection from="D1D2.160.00" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="r" state="O"/>
    <connection from="D1D2.160.00" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="s" state="O"/>
    <connection from="D1D2.160.00" to="D2D3" fromLane="1" toLane="1" via=":D2_11_1" tl="D2" linkIndex="12" dir="s" state="O"/>
    <connection from="D1D2.160.00" to="D2C2" fromLane="2" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="l" state="o"/>
    <connection from="D1D2.160.00" to="D2D1" fromLane="2" toLane="1" via=":D2_14_0" tl="D2" linkIndex="14" dir="t" state="o"/>
    <connection from="D1E1" to="D1E1.160.00" fromLane="0" toLane="0" via=":D1E1.160.00_0_0" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.160.00" fromLane="1" toLane="1" via=":D1E1.160.00_0_1" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.160.00" fromLane="1" toLane="2" via=":D1E1.160.00_0_2" dir="s" state="M"/>
    <connection from="D1E1.160.00" to="E1E0" fromLane="0" toLane="0" via=":E1_15_0" tl="E1" linkIndex="15" dir="r" state="o"/>
    <connection from="D1E1.160.00" to="E1right1" fromLane="0" toLane="0" via=":E1_16_0" tl="E1" linkIndex="16" dir="s" state="o"/>
    <connection from="D1E1.160.00" to="E1right1" fromLane="1" toLane="1" via=":E1_16_1" tl="E1" linkIndex="17" dir="s" state="o"/>
    <connection from="D1E1.160.00" to="E1E2" fromLane="2" toLane="1" via=":E1_18_0" tl="E1" linkIndex="18" dir="l" state="o"/>
    <connection from="D1E1.160.00" to="E1D1" fromLane="2" toLane="1" via=":E1_19_0" tl="E1" linkIndex="19" dir="t" state="o"/>
    <connection from="D2C2" to="D2C2.160.00" fromLane="0" toLane="0" via=":D2C2.160.00_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.160.00" fromLane="1" toLane="1" via=":D2C2.160.00_0_1" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.160.00" fromLane="1" toLane="2" via=":D2C2.160.00_0_2" dir="s" state="M"/>
    <connection from="D2C2.160.00" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="D2C2.160.00" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2.160.00" to="C2B2" fromLane="1" toLane="1" via=":C2_6_1" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="D2C2.160.00" to="C2C1" fromLane="2" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2.160.00" to="C2D2" fromLane="2" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="t" state="o"/>
    <connection from="D2D1" to="D2D1.160.00" fromLane="0" toLane="0" via=":D2D1.160.00_0_0" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.160.00" fromLane="1" toLane="1" via=":D2D1.160.00_0_1" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.160.00" fromLane="1" toLane="2" via=":D2D1.160.00_0_2" dir="s" state="M"/>
    <connection from="D2D1.160.00" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1.160.00" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1.160.00" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1.160.00" to="D1E1" fromLane="2" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1.160.00" to="D1D2" fromLane="2" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="t" state="o"/>
    <connection from="D2D3" to="D2D3.160.00" fromLane="0" toLane="0" via=":D2D3.160.00_0_0" dir="s" state="M"/>
    <connection from="D2D3" to="D2D3.160.00" fromLane="1" toLane="1" via=":D2D3.160.00_0_1" dir="s" state="M"/>
    <connection from="D2D3" to="D2D3.160.00" fromLane="1" toLane="2" via=":D2D3.160.00_0_2" dir="s" state="M"/>
    <connection from="D2D3.160.00" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="r" state="O"/>
    <connection from="D2D3.160.00" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="s" state="O"/>
    <connection from="D2D3.160.00" to="D3D4" fromLane="1" toLane="1" via=":D3_11_1" tl="D3" linkIndex="12" dir="s" state="O"/>
    <connection from="D2D3.160.00" to="D3C3" fromLane="2" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="l" state="o"/>
    <connection from="D2D3.160.00" to="D3D2" fromLane="2" toLane="1" via=":D3_14_0" tl="D3" linkIndex="14" dir="t" state="o"/>
    <connection from="D2E2" to="D2E2.160.00" fromLane="0" toLane="0" via=":D2E2.160.00_0_0" dir="s" state="M"/>
    <connection from="D2E2" to="D2E2.160.00" fromLane="1" toLane="1" via=":D2E2.160.00_0_1" dir="s" state="M"/>
    <connection from="D2E2" to="D2E2.160.00" fromLane="1" toLane="2" via=":D2E2.160.00_0_2" dir="s" state="M"/>
    <connection from="D2E2.160.00" to="E2E1" fromLane="0" toLane="0" via=":E2_15_0" tl="E2" linkIndex="15" dir="r" state="o"/>
    <connection from="D2E2.160.00" to="E2right2" fromLane="0" toLane="0" via=":E2_16_0" tl="E2" linkIndex="16" dir="s" state="o"/>
    <connection from="D2E2.160.00" to="E2right2" fromLane="1" toLane="1" via=":E2_16_1" tl="E2" linkIndex="17" dir="s" state="o"/>
    <connection from="D2E2.160.00" to="E2E3" fromLane="2" toLane="1" via=":E2_18_0" tl="E2" linkIndex="18" dir="l" state="o"/>
    <connection from="D2E2.160.00" to="E2D2" fromLane="2" toLane="1" via=":E2_19_0" tl="E2" linkIndex="19" dir="t" state="o"/>
    <connection from="D3C3" to="D3C3.160.00" fromLane="0" toLane="0" via=":D3C3.160.00_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.160.00" fromLane="1" toLane="1" via=":D3C3.160.00_0_1" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.160.00" fromLane="1" toLane="2" via=":D3C3.160.00_0_2" dir="s" state="M"/>
    <connection from="D3C3.160.00" to="C3C4" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="r" state="o"/>
    <connection from="D3C3.160.00" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3.160.00" to="C3B3" fromLane="1" toLane="1" via=":C3_6_1" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="D3C3.160.00" to="C3C2" fromLane="2" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3.160.00" to="C3D3" fromLane="2" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="t" state="o"/>
    <connection from="D3D2" to="D3D2.160.00" fromLane="0" toLane="0" via=":D3D2.160.00_0_0" dir="s" state="M"/>
    <connection from="D3D2" to="D3D2.160.00" fromLane="1" toLane="1" via=":D3D2.160.00_0_1" dir="s" state="M"/>
    <connection from="D3D2" to="D3D2.160.00" fromLane="1" toLane="2" via=":D3D2.160.00_0_2" dir="s" state="M"/>
    <connection from="D3D2.160.00" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2.160.00" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2.160.00" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2.160.00" to="D2E2" fromLane="2" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D2.160.00" to="D2D3" fromLane="2" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="t" state="o"/>
    <connection from="D3D4" to="D3D4.160.00" fromLane="0" toLane="0" via=":D3D4.160.00_0_0" dir="s" state="M"/>
    <connection from="D3D4" to="D3D4.160.00" fromLane="1" toLane="1" via=":D3D4.160.00_0_1" dir="s" state="M"/>
    <connection from="D3D4" to="D3D4.160.00" fromLane="1" toLane="2" via=":D3D4.160.00_0_2" dir="s" state="M"/>
    <connection from="D3D4.160.00" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="r" state="O"/>
    <connection from="D3D4.160.00" to="D4top3" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="s" state="O"/>
    <connection from="D3D4.160.00" to="D4top3" fromLane="1" toLane="1" via=":D4_11_1" tl="D4" linkIndex="12" dir="s" state="O"/>
    <connection from="D3D4.160.00" to="D4C4" fromLane="2" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="l" state="o"/>
    <connection from="D3D4.160.00" to="D4D3" fromLane="2" toLane="1" via=":D4_14_0" tl="D4" linkIndex="14" dir="t" state="o"/>
    <connection from="D3E3" to="D3E3.160.00" fromLane="0" toLane="0" via=":D3E3.160.00_0_0" dir="s" state="M"/>
    <connection from="D3E3" to="D3E3.160.00" fromLane="1" toLane="1" via=":D3E3.160.00_0_1" dir="s" state="M"/>
    <connection from="D3E3" to="D3E3.160.00" fromLane="1" toLane="2" via=":D3E3.160.00_0_2" dir="s" state="M"/>
    <connection from="D3E3.160.00" to="E3E2" fromLane="0" toLane="0" via=":E3_15_0" tl="E3" linkIndex="15" dir="r" state="o"/>
    <connection from="D3E3.160.00" to="E3right3" fromLane="0" toLane="0" via=":E3_16_0" tl="E3" linkIndex="16" dir="s" state="o"/>
    <connection from="D3E3.160.00" to="E3right3" fromLane="1" toLane="1" via=":E3_16_1" tl="E3" linkIndex="17" dir="s" state="o"/>
    <connection from="D3E3.160.00" to="E3E4" fromLane="2" toLane="1" via=":E3_18_0" tl="E3" linkIndex="18" dir="l" state="o"/>
    <connection from="D3E3.160.00" to="E3D3" fromLane="2" toLane="1" via=":E3_19_0" tl="E3" linkIndex="19" dir="t" state="o"/>
    <connection from="D4C4" to="D4C4.160.00" fromLane="0" toLane="0" via=":D4C4.160.00_0_0" dir="s" state="M"/>
    <connection from="D4C4" to="D4C4.160.00" fromLane="1" toLane="1" via=":D4C4.160.00_0_1" dir="s" state="M"/>
    <connection from="D4C4" to="D4C4.160.00" fromLane="1" toLane="2" via=":D4C4.160.00_0_2" dir="s" state="M"/>
    <connection from="D4C4.160.00" to="C4top2" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="r" state="o"/>
    <connection from="D4C4.160.00" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4.160.00" to="C4B4" fromLane="1" toLane="1" via=":C4_6_1" tl="C4" linkIndex="7" dir="s" state="o"/>
    <connection from="D4C4.160.00" to="C4C3" fromLane="2" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="D4C4.160.00" to="C4D4" fromLane="2" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="t" state="o"/>
    <connection from="D4D3" to="D4D3.160.00" fromLane="0" toLane="0" via=":D4D3.160.00_0_0" dir="s" state="M"/>
    <connection from="D4D3" to="D4D3.160.00" fromLane="1" toLane="1" via=":D4D3.160.00_0_1" dir="s" state="M"/>
    <connection from="D4D3" to="D4D3.160.00" fromLane="1" toLane="2" via=":D4D3.160.00_0_2" dir="s" state="M"/>
    <connection from="D4D3.160.00" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3.160.00" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3.160.00" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3.160.00" to="D3E3" fromLane="2" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D3.160.00" to="D3D4" fromLane="2" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="t" state="o"/>
    <connection from="D4E4" to="D4E4.160.00" fromLane="0" toLane="0" via=":D4E4.160.00_0_0" dir="s" state="M"/>
    <connection from="D4E4" to="D4E4.160.00" fromLane="1" toLane="1" via=":D4E4.160.00_0_1" dir="s" state="M"/>
    <connection from="D4E4" to="D4E4.160.00" fromLane="1" toLane="2" via=":D4E4.160.00_0_2" dir="s" state="M"/>
    <connection from="D4E4.160.00" to="E4E3" fromLane="0" toLane="0" via=":E4_15_0" tl="E4" linkIndex="15" dir="r" state="o"/>
    <connection from="D4E4.160.00" to="E4right4" fromLane="0" toLane="0" via=":E4_16_0" tl="E4" linkIndex="16" dir="s" state="o"/>
    <connection from="D4E4.160.00" to="E4right4" fromLane="1" toLane="1" via=":E4_16_1" tl="E4" linkIndex="17" dir="s" state="o"/>
    <connection from="D4E4.160.00" to="E4top4" fromLane="2" toLane="1" via=":E4_18_0" tl="E4" linkIndex="18" dir="l" state="o"/>
    <connection from="D4E4.160.00" to="E4D4" fromLane="2" toLane="1" via=":E4_19_0" tl="E4" linkIndex="19" dir="t" state="o"/>
    <connection from="D4top3" to="top3D4" fromLane="1" toLane="1" via=":top3_0_0" dir="t" state="M"/>
    <connection from="E0D0" to="E0D0.160.00" fromLane="0" toLane="0" via=":E0D0.160.00_0_0" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.160.00" fromLane="1" toLane="1" via=":E0D0.160.00_0_1" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.160.00" fromLane="1" toLane="2" via=":E0D0.160.00_0_2" dir="s" state="M"/>
    <connection from="E0D0.160.00" to="D0D1" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="r" state="o"/>
    <connection from="E0D0.160.00" to="D0C0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0.160.00" to="D0C0" fromLane="1" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="o"/>
    <connection from="E0D0.160.00" to="D0bottom3" fromLane="2" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="E0D0.160.00" to="D0E0" fromLane="2" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="t" state="o"/>
    <connection from="E0E1" to="E0E1.160.00" fromLane="0" toLane="0" via=":E0E1.160.00_0_0" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.160.00" fromLane="1" toLane="1" via=":E0E1.160.00_0_1" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.160.00" fromLane="1" toLane="2" via=":E0E1.160.00_0_2" dir="s" state="M"/>
    <connection from="E0E1.160.00" to="E1right1" fromLane="0" toLane="0" via=":E1_10_0" tl="E1" linkIndex="10" dir="r" state="O"/>
    <connection from="E0E1.160.00" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" tl="E1" linkIndex="11" dir="s" state="O"/>
    <connection from="E0E1.160.00" to="E1E2" fromLane="1" toLane="1" via=":E1_11_1" tl="E1" linkIndex="12" dir="s" state="O"/>
    <connection from="E0E1.160.00" to="E1D1" fromLane="2" toLane="1" via=":E1_13_0" tl="E1" linkIndex="13" dir="l" state="o"/>
    <connection from="E0E1.160.00" to="E1E0" fromLane="2" toLane="1" via=":E1_14_0" tl="E1" linkIndex="14" dir="t" state="o"/>
    <connection from="E0bottom4" to="bottom4E0" fromLane="1" toLane="1" via=":bottom4_0_0" dir="t" state="M"/>
    <connection from="E0right0" to="right0E0" fromLane="1" toLane="1" via=":right0_0_0" dir="t" state="M"/>
    <connection from="E1D1" to="E1D1.160.00" fromLane="0" toLane="0" via=":E1D1.160.00_0_0" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.160.00" fromLane="1" toLane="1" via=":E1D1.160.00_0_1" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.160.00" fromLane="1" toLane="2" via=":E1D1.160.00_0_2" dir="s" state="M"/>
    <connection from="E1D1.160.00" to="D1D2" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="r" state="o"/>
    <connection from="E1D1.160.00" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1.160.00" to="D1C1" fromLane="1" toLane="1" via=":D1_6_1" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="E1D1.160.00" to="D1D0" fromLane="2" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1.160.00" to="D1E1" fromLane="2" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="t" state="o"/>
    <connection from="E1E0" to="E1E0.160.00" fromLane="0" toLane="0" via=":E1E0.160.00_0_0" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.160.00" fromLane="1" toLane="1" via=":E1E0.160.00_0_1" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.160.00" fromLane="1" toLane="2" via=":E1E0.160.00_0_2" dir="s" state="M"/>
    <connection from="E1E0.160.00" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0.160.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0.160.00" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0.160.00" to="E0right0" fromLane="2" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E0.160.00" to="E0E1" fromLane="2" toLane="1" via=":E0_4_0" tl="E0" linkIndex="4" dir="t" state="o"/>
    <connection from="E1E2" to="E1E2.160.00" fromLane="0" toLane="0" via=":E1E2.160.00_0_0" dir="s" state="M"/>
    <connection from="E1E2" to="E1E2.160.00" fromLane="1" toLane="1" via=":E1E2.160.00_0_1" dir="s" state="M"/>
    <connection from="E1E2" to="E1E2.160.00" fromLane="1" toLane="2" via=":E1E2.160.00_0_2" dir="s" state="M"/>
    <connection from="E1E2.160.00" to="E2right2" fromLane="0" toLane="0" via=":E2_10_0" tl="E2" linkIndex="10" dir="r" state="O"/>
    <connection from="E1E2.160.00" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" tl="E2" linkIndex="11" dir="s" state="O"/>
    <connection from="E1E2.160.00" to="E2E3" fromLane="1" toLane="1" via=":E2_11_1" tl="E2" linkIndex="12" dir="s" state="O"/>
    <connection from="E1E2.160.00" to="E2D2" fromLane="2" toLane="1" via=":E2_13_0" tl="E2" linkIndex="13" dir="l" state="o"/>
    <connection from="E1E2.160.00" to="E2E1" fromLane="2" toLane="1" via=":E2_14_0" tl="E2" linkIndex="14" dir="t" state="o"/>
    <connection from="E1right1" to="right1E1" fromLane="1" toLane="1" via=":right1_0_0" dir="t" state="M"/>
    <connection from="E2D2" to="E2D2.160.00" fromLane="0" toLane="0" via=":E2D2.160.00_0_0" dir="s" state="M"/>
    <connection from="E2D2" to="E2D2.160.00" fromLane="1" toLane="1" via=":E2D2.160.00_0_1" dir="s" state="M"/>
    <connection from="E2D2" to="E2D2.160.00" fromLane="1" toLane="2" via=":E2D2.160.00_0_2" dir="s" state="M"/>
    <connection from="E2D2.160.00" to="D2D3" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="r" state="o"/>
    <connection from="E2D2.160.00" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2.160.00" to="D2C2" fromLane="1" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="E2D2.160.00" to="D2D1" fromLane="2" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="E2D2.160.00" to="D2E2" fromLane="2" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="t" state="o"/>
    <connection from="E2E1" to="E2E1.160.00" fromLane="0" toLane="0" via=":E2E1.160.00_0_0" dir="s" state="M"/>
    <connection from="E2E1" to="E2E1.160.00" fromLane="1" toLane="1" via=":E2E1.160.00_0_1" dir="s" state="M"/>
    <connection from="E2E1" to="E2E1.160.00" fromLane="1" toLane="2" via=":E2E1.160.00_0_2" dir="s" state="M"/>
    <connection from="E2E1.160.00" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1.160.00" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1.160.00" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1.160.00" to="E1right1" fromLane="2" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E1.160.00" to="E1E2" fromLane="2" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="t" state="o"/>
    <connection from="E2E3" to="E2E3.160.00" fromLane="0" toLane="0" via=":E2E3.160.00_0_0" dir="s" state="M"/>
    <connection from="E2E3" to="E2E3.160.00" fromLane="1" toLane="1" via=":E2E3.160.00_0_1" dir="s" state="M"/>
    <connection from="E2E3" to="E2E3.160.00" fromLane="1" toLane="2" via=":E2E3.160.00_0_2" dir="s" state="M"/>
    <connection from="E2E3.160.00" to="E3right3" fromLane="0" toLane="0" via=":E3_10_0" tl="E3" linkIndex="10" dir="r" state="O"/>
    <connection from="E2E3.160.00" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" tl="E3" linkIndex="11" dir="s" state="O"/>
    <connection from="E2E3.160.00" to="E3E4" fromLane="1" toLane="1" via=":E3_11_1" tl="E3" linkIndex="12" dir="s" state="O"/>
    <connection from="E2E3.160.00" to="E3D3" fromLane="2" toLane="1" via=":E3_13_0" tl="E3" linkIndex="13" dir="l" state="o"/>
    <connection from="E2E3.160.00" to="E3E2" fromLane="2" toLane="1" via=":E3_14_0" tl="E3" linkIndex="14" dir="t" state="o"/>
    <connection from="E2right2" to="right2E2" fromLane="1" toLane="1" via=":right2_0_0" dir="t" state="M"/>
    <connection from="E3D3" to="E3D3.160.00" fromLane="0" toLane="0" via=":E3D3.160.00_0_0" dir="s" state="M"/>
    <connection from="E3D3" to="E3D3.160.00" fromLane="1" toLane="1" via=":E3D3.160.00_0_1" dir="s" state="M"/>
    <connection from="E3D3" to="E3D3.160.00" fromLane="1" toLane="2" via=":E3D3.160.00_0_2" dir="s" state="M"/>
    <connection from="E3D3.160.00" to="D3D4" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="r" state="o"/>
    <connection from="E3D3.160.00" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3.160.00" to="D3C3" fromLane="1" toLane="1" via=":D3_6_1" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="E3D3.160.00" to="D3D2" fromLane="2" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="E3D3.160.00" to="D3E3" fromLane="2" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="t" state="o"/>
    <connection from="E3E2" to="E3E2.160.00" fromLane="0" toLane="0" via=":E3E2.160.00_0_0" dir="s" state="M"/>
    <connection from="E3E2" to="E3E2.160.00" fromLane="1" toLane="1" via=":E3E2.160.00_0_1" dir="s" state="M"/>
    <connection from="E3E2" to="E3E2.160.00" fromLane="1" toLane="2" via=":E3E2.160.00_0_2" dir="s" state="M"/>
    <connection from="E3E2.160.00" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2.160.00" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2.160.00" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2.160.00" to="E2right2" fromLane="2" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E2.160.00" to="E2E3" fromLane="2" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="t" state="o"/>
    <connection from="E3E4" to="E3E4.160.00" fromLane="0" toLane="0" via=":E3E4.160.00_0_0" dir="s" state="M"/>
    <connection from="E3E4" to="E3E4.160.00" fromLane="1" toLane="1" via=":E3E4.160.00_0_1" dir="s" state="M"/>
    <connection from="E3E4" to="E3E4.160.00" fromLane="1" toLane="2" via=":E3E4.160.00_0_2" dir="s" state="M"/>
    <connection from="E3E4.160.00" to="E4right4" fromLane="0" toLane="0" via=":E4_10_0" tl="E4" linkIndex="10" dir="r" state="O"/>
    <connection from="E3E4.160.00" to="E4top4" fromLane="0" toLane="0" via=":E4_11_0" tl="E4" linkIndex="11" dir="s" state="O"/>
    <connection from="E3E4.160.00" to="E4top4" fromLane="1" toLane="1" via=":E4_11_1" tl="E4" linkIndex="12" dir="s" state="O"/>
    <connection from="E3E4.160.00" to="E4D4" fromLane="2" toLane="1" via=":E4_13_0" tl="E4" linkIndex="13" dir="l" state="o"/>
    <connection from="E3E4.160.00" to="E4E3" fromLane="2" toLane="1" via=":E4_14_0" tl="E4" linkIndex="14" dir="t" state="o"/>
    <connection from="E3right3" to="right3E3" fromLane="1" toLane="1" via=":right3_0_0" dir="t" state="M"/>
    <connection from="E4D4" to="E4D4.160.00" fromLane="0" toLane="0" via=":E4D4.160.00_0_0" dir="s" state="M"/>
    <connection from="E4D4" to="E4D4.160.00" fromLane="1" toLane="1" via=":E4D4.160.00_0_1" dir="s" state="M"/>
    <connection from="E4D4" to="E4D4.160.00" fromLane="1" toLane="2" via=":E4D4.160.00_0_2" dir="s" state="M"/>
    <connection from="E4D4.160.00" to="D4top3" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="r" state="o"/>
    <connection from="E4D4.160.00" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4.160.00" to="D4C4" fromLane="1" toLane="1" via=":D4_6_1" tl="D4" linkIndex="7" dir="s" state="o"/>
    <connection from="E4D4.160.00" to="D4D3" fromLane="2" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="E4D4.160.00" to="D4E4" fromLane="2" toLane="1" via=":D4_9_0" tl="D4" linkIndex="9" dir="t" state="o"/>
    <connection from="E4E3" to="E4E3.160.00" fromLane="0" toLane="0" via=":E4E3.160.00_0_0" dir="s" state="M"/>
    <connection from="E4E3" to="E4E3.160.00" fromLane="1" toLane="1" via=":E4E3.160.00_0_1" dir="s" state="M"/>
    <connection from="E4E3" to="E4E3.160.00" fromLane="1" toLane="2" via=":E4E3.160.00_0_2" dir="s" state="M"/>
    <connection from="E4E3.160.00" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3.160.00" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3.160.00" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3.160.00" to="E3right3" fromLane="2" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E4E3.160.00" to="E3E4" fromLane="2" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="t" state="o"/>
    <connection from="E4right4" to="right4E4" fromLane="1" toLane="1" via=":right4_0_0" dir="t" state="M"/>
    <connection from="E4top4" to="top4E4" fromLane="1" toLane="1" via=":top4_0_0" dir="t" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.160.00" fromLane="0" toLane="0" via=":bottom0A0.160.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.160.00" fromLane="1" toLane="1" via=":bottom0A0.160.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.160.00" fromLane="1" toLane="2" via=":bottom0A0.160.00_0_2" dir="s" state="M"/>
    <connection from="bottom0A0.160.00" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom0A0.160.00" to="A0A1" fromLane="0" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom0A0.160.00" to="A0A1" fromLane="1" toLane="1" via=":A0_11_1" tl="A0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom0A0.160.00" to="A0left0" fromLane="2" toLane="1" via=":A0_13_0" tl="A0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom0A0.160.00" to="A0bottom0" fromLane="2" toLane="1" via=":A0_14_0" tl="A0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.160.00" fromLane="0" toLane="0" via=":bottom1B0.160.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.160.00" fromLane="1" toLane="1" via=":bottom1B0.160.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.160.00" fromLane="1" toLane="2" via=":bottom1B0.160.00_0_2" dir="s" state="M"/>
    <connection from="bottom1B0.160.00" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom1B0.160.00" to="B0B1" fromLane="0" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom1B0.160.00" to="B0B1" fromLane="1" toLane="1" via=":B0_11_1" tl="B0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom1B0.160.00" to="B0A0" fromLane="2" toLane="1" via=":B0_13_0" tl="B0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom1B0.160.00" to="B0bottom1" fromLane="2" toLane="1" via=":B0_14_0" tl="B0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom2C0" to="bottom2C0.160.00" fromLane="0" toLane="0" via=":bottom2C0.160.00_0_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.160.00" fromLane="1" toLane="1" via=":bottom2C0.160.00_0_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.160.00" fromLane="1" toLane="2" via=":bottom2C0.160.00_0_2" dir="s" state="M"/>
    <connection from="bottom2C0.160.00" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom2C0.160.00" to="C0C1" fromLane="0" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom2C0.160.00" to="C0C1" fromLane="1" toLane="1" via=":C0_11_1" tl="C0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom2C0.160.00" to="C0B0" fromLane="2" toLane="1" via=":C0_13_0" tl="C0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom2C0.160.00" to="C0bottom2" fromLane="2" toLane="1" via=":C0_14_0" tl="C0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom3D0" to="bottom3D0.160.00" fromLane="0" toLane="0" via=":bottom3D0.160.00_0_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.160.00" fromLane="1" toLane="1" via=":bottom3D0.160.00_0_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.160.00" fromLane="1" toLane="2" via=":bottom3D0.160.00_0_2" dir="s" state="M"/>
    <connection from="bottom3D0.160.00" to="D0E0" fromLane="0" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom3D0.160.00" to="D0D1" fromLane="0" toLane="0" via=":D0_11_0" tl="D0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom3D0.160.00" to="D0D1" fromLane="1" toLane="1" via=":D0_11_1" tl="D0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom3D0.160.00" to="D0C0" fromLane="2" toLane="1" via=":D0_13_0" tl="D0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom3D0.160.00" to="D0bottom3" fromLane="2" toLane="1" via=":D0_14_0" tl="D0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom4E0" to="bottom4E0.160.00" fromLane="0" toLane="0" via=":bottom4E0.160.00_0_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.160.00" fromLane="1" toLane="1" via=":bottom4E0.160.00_0_1" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.160.00" fromLane="1" toLane="2" via=":bottom4E0.160.00_0_2" dir="s" state="M"/>
    <connection from="bottom4E0.160.00" to="E0right0" fromLane="0" toLane="0" via=":E0_10_0" tl="E0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom4E0.160.00" to="E0E1" fromLane="0" toLane="0" via=":E0_11_0" tl="E0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom4E0.160.00" to="E0E1" fromLane="1" toLane="1" via=":E0_11_1" tl="E0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom4E0.160.00" to="E0D0" fromLane="2" toLane="1" via=":E0_13_0" tl="E0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom4E0.160.00" to="E0bottom4" fromLane="2" toLane="1" via=":E0_14_0" tl="E0" linkIndex="14" dir="t" state="o"/>
    <connection from="left0A0" to="left0A0.160.00" fromLane="0" toLane="0" via=":left0A0.160.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.160.00" fromLane="1" toLane="1" via=":left0A0.160.00_0_1" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.160.00" fromLane="1" toLane="2" via=":left0A0.160.00_0_2" dir="s" state="M"/>
    <connection from="left0A0.160.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_15_0" tl="A0" linkIndex="15" dir="r" state="o"/>
    <connection from="left0A0.160.00" to="A0B0" fromLane="0" toLane="0" via=":A0_16_0" tl="A0" linkIndex="16" dir="s" state="o"/>
    <connection from="left0A0.160.00" to="A0B0" fromLane="1" toLane="1" via=":A0_16_1" tl="A0" linkIndex="17" dir="s" state="o"/>
    <connection from="left0A0.160.00" to="A0A1" fromLane="2" toLane="1" via=":A0_18_0" tl="A0" linkIndex="18" dir="l" state="o"/>
    <connection from="left0A0.160.00" to="A0left0" fromLane="2" toLane="1" via=":A0_19_0" tl="A0" linkIndex="19" dir="t" state="o"/>
    <connection from="left1A1" to="left1A1.160.00" fromLane="0" toLane="0" via=":left1A1.160.00_0_0" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.160.00" fromLane="1" toLane="1" via=":left1A1.160.00_0_1" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.160.00" fromLane="1" toLane="2" via=":left1A1.160.00_0_2" dir="s" state="M"/>
    <connection from="left1A1.160.00" to="A1A0" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="r" state="o"/>
    <connection from="left1A1.160.00" to="A1B1" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="s" state="o"/>
    <connection from="left1A1.160.00" to="A1B1" fromLane="1" toLane="1" via=":A1_16_1" tl="A1" linkIndex="17" dir="s" state="o"/>
    <connection from="left1A1.160.00" to="A1A2" fromLane="2" toLane="1" via=":A1_18_0" tl="A1" linkIndex="18" dir="l" state="o"/>
    <connection from="left1A1.160.00" to="A1left1" fromLane="2" toLane="1" via=":A1_19_0" tl="A1" linkIndex="19" dir="t" state="o"/>
    <connection from="left2A2" to="left2A2.160.00" fromLane="0" toLane="0" via=":left2A2.160.00_0_0" dir="s" state="M"/>
    <connection from="left2A2" to="left2A2.160.00" fromLane="1" toLane="1" via=":left2A2.160.00_0_1" dir="s" state="M"/>
    <connection from="left2A2" to="left2A2.160.00" fromLane="1" toLane="2" via=":left2A2.160.00_0_2" dir="s" state="M"/>
    <connection from="left2A2.160.00" to="A2A1" fromLane="0" toLane="0" via=":A2_15_0" tl="A2" linkIndex="15" dir="r" state="o"/>
    <connection from="left2A2.160.00" to="A2B2" fromLane="0" toLane="0" via=":A2_16_0" tl="A2" linkIndex="16" dir="s" state="o"/>
    <connection from="left2A2.160.00" to="A2B2" fromLane="1" toLane="1" via=":A2_16_1" tl="A2" linkIndex="17" dir="s" state="o"/>
    <connection from="left2A2.160.00" to="A2A3" fromLane="2" toLane="1" via=":A2_18_0" tl="A2" linkIndex="18" dir="l" state="o"/>
    <connection from="left2A2.160.00" to="A2left2" fromLane="2" toLane="1" via=":A2_19_0" tl="A2" linkIndex="19" dir="t" state="o"/>
    <connection from="left3A3" to="left3A3.160.00" fromLane="0" toLane="0" via=":left3A3.160.00_0_0" dir="s" state="M"/>
    <connection from="left3A3" to="left3A3.160.00" fromLane="1" toLane="1" via=":left3A3.160.00_0_1" dir="s" state="M"/>
    <connection from="left3A3" to="left3A3.160.00" fromLane="1" toLane="2" via=":left3A3.160.00_0_2" dir="s" state="M"/>
    <connection from="left3A3.160.00" to="A3A2" fromLane="0" toLane="0" via=":A3_15_0" tl="A3" linkIndex="15" dir="r" state="o"/>
    <connection from="left3A3.160.00" to="A3B3" fromLane="0" toLane="0" via=":A3_16_0" tl="A3" linkIndex="16" dir="s" state="o"/>
    <connection from="left3A3.160.00" to="A3B3" fromLane="1" toLane="1" via=":A3_16_1" tl="A3" linkIndex="17" dir="s" state="o"/>
    <connection from="left3A3.160.00" to="A3A4" fromLane="2" toLane="1" via=":A3_18_0" tl="A3" linkIndex="18" dir="l" state="o"/>
    <connection from="left3A3.160.00" to="A3left3" fromLane="2" toLane="1" via=":A3_19_0" tl="A3" linkIndex="19" dir="t" state="o"/>
    <connection from="left4A4" to="left4A4.160.00" fromLane="0" toLane="0" via=":left4A4.160.00_0_0" dir="s" state="M"/>
    <connection from="left4A4" to="left4A4.160.00" fromLane="1" toLane="1" via=":left4A4.160.00_0_1" dir="s" state="M"/>
    <connection from="left4A4" to="left4A4.160.00" fromLane="1" toLane="2" via=":left4A4.160.00_0_2" dir="s" state="M"/>
    <connection from="left4A4.160.00" to="A4A3" fromLane="0" toLane="0" via=":A4_15_0" tl="A4" linkIndex="15" dir="r" state="o"/>
    <connection from="left4A4.160.00" to="A4B4" fromLane="0" toLane="0" via=":A4_16_0" tl="A4" linkIndex="16" dir="s" state="o"/>
    <connection from="left4A4.160.00" to="A4B4" fromLane="1" toLane="1" via=":A4_16_1" tl="A4" linkIndex="17" dir="s" state="o"/>
    <connection from="left4A4.160.00" to="A4top0" fromLane="2" toLane="1" via=":A4_18_0" tl="A4" linkIndex="18" dir="l" state="o"/>
    <connection from="left4A4.160.00" to="A4left4" fromLane="2" toLane="1" via=":A4_19_0" tl="A4" linkIndex="19" dir="t" state="o"/>
    <connection from="right0E0" to="right0E0.160.00" fromLane="0" toLane="0" via=":right0E0.160.00_0_0" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.160.00" fromLane="1" toLane="1" via=":right0E0.160.00_0_1" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.160.00" fromLane="1" toLane="2" via=":right0E0.160.00_0_2" dir="s" state="M"/>
    <connection from="right0E0.160.00" to="E0E1" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="r" state="o"/>
    <connection from="right0E0.160.00" to="E0D0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0.160.00" to="E0D0" fromLane="1" toLane="1" via=":E0_6_1" tl="E0" linkIndex="7" dir="s" state="o"/>
    <connection from="right0E0.160.00" to="E0bottom4" fromLane="2" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="right0E0.160.00" to="E0right0" fromLane="2" toLane="1" via=":E0_9_0" tl="E0" linkIndex="9" dir="t" state="o"/>
    <connection from="right1E1" to="right1E1.160.00" fromLane="0" toLane="0" via=":right1E1.160.00_0_0" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.160.00" fromLane="1" toLane="1" via=":right1E1.160.00_0_1" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.160.00" fromLane="1" toLane="2" via=":right1E1.160.00_0_2" dir="s" state="M"/>
    <connection from="right1E1.160.00" to="E1E2" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="r" state="o"/>
    <connection from="right1E1.160.00" to="E1D1" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1.160.00" to="E1D1" fromLane="1" toLane="1" via=":E1_6_1" tl="E1" linkIndex="7" dir="s" state="o"/>
    <connection from="right1E1.160.00" to="E1E0" fromLane="2" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="l" state="o"/>
    <connection from="right1E1.160.00" to="E1right1" fromLane="2" toLane="1" via=":E1_9_0" tl="E1" linkIndex="9" dir="t" state="o"/>
    <connection from="right2E2" to="right2E2.160.00" fromLane="0" toLane="0" via=":right2E2.160.00_0_0" dir="s" state="M"/>
    <connection from="right2E2" to="right2E2.160.00" fromLane="1" toLane="1" via=":right2E2.160.00_0_1" dir="s" state="M"/>
    <connection from="right2E2" to="right2E2.160.00" fromLane="1" toLane="2" via=":right2E2.160.00_0_2" dir="s" state="M"/>
    <connection from="right2E2.160.00" to="E2E3" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="r" state="o"/>
    <connection from="right2E2.160.00" to="E2D2" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2E2.160.00" to="E2D2" fromLane="1" toLane="1" via=":E2_6_1" tl="E2" linkIndex="7" dir="s" state="o"/>
    <connection from="right2E2.160.00" to="E2E1" fromLane="2" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="l" state="o"/>
    <connection from="right2E2.160.00" to="E2right2" fromLane="2" toLane="1" via=":E2_9_0" tl="E2" linkIndex="9" dir="t" state="o"/>
    <connection from="right3E3" to="right3E3.160.00" fromLane="0" toLane="0" via=":right3E3.160.00_0_0" dir="s" state="M"/>
    <connection from="right3E3" to="right3E3.160.00" fromLane="1" toLane="1" via=":right3E3.160.00_0_1" dir="s" state="M"/>
    <connection from="right3E3" to="right3E3.160.00" fromLane="1" toLane="2" via=":right3E3.160.00_0_2" dir="s" state="M"/>
    <connection from="right3E3.160.00" to="E3E4" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="r" state="o"/>
    <connection from="right3E3.160.00" to="E3D3" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3E3.160.00" to="E3D3" fromLane="1" toLane="1" via=":E3_6_1" tl="E3" linkIndex="7" dir="s" state="o"/>
    <connection from="right3E3.160.00" to="E3E2" fromLane="2" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="l" state="o"/>
    <connection from="right3E3.160.00" to="E3right3" fromLane="2" toLane="1" via=":E3_9_0" tl="E3" linkIndex="9" dir="t" state="o"/>
    <connection from="right4E4" to="right4E4.160.00" fromLane="0" toLane="0" via=":right4E4.160.00_0_0" dir="s" state="M"/>
    <connection from="right4E4" to="right4E4.160.00" fromLane="1" toLane="1" via=":right4E4.160.00_0_1" dir="s" state="M"/>
    <connection from="right4E4" to="right4E4.160.00" fromLane="1" toLane="2" via=":right4E4.160.00_0_2" dir="s" state="M"/>
    <connection from="right4E4.160.00" to="E4top4" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="r" state="o"/>
    <connection from="right4E4.160.00" to="E4D4" fromLane="0" toLane="0" via=":E4_6_0" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="right4E4.160.00" to="E4D4" fromLane="1" toLane="1" via=":E4_6_1" tl="E4" linkIndex="7" dir="s" state="o"/>
    <connection from="right4E4.160.00" to="E4E3" fromLane="2" toLane="1" via=":E4_8_0" tl="E4" linkIndex="8" dir="l" state="o"/>
    <connection from="right4E4.160.00" to="E4right4" fromLane="2" toLane="1" via=":E4_9_0" tl="E4" linkIndex="9" dir="t" state="o"/>
    <connection from="top0A4" to="top0A4.160.00" fromLane="0" toLane="0" via=":top0A4.160.00_0_0" dir="s" state="M"/>
    <connection from="top0A4" to="top0A4.160.00" fromLane="1" toLane="1" via=":top0A4.160.00_0_1" dir="s" state="M"/>
    <connection from="top0A4" to="top0A4.160.00" fromLane="1" toLane="2" via=":top0A4.160.00_0_2" dir="s" state="M"/>
    <connection from="top0A4.160.00" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A4.160.00" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A4.160.00" to="A4A3" fromLane="1" toLane="1" via=":A4_1_1" tl="A4" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A4.160.00" to="A4B4" fromLane="2" toLane="1" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="top0A4.160.00" to="A4top0" fromLane="2" toLane="1" via=":A4_4_0" tl="A4" linkIndex="4" dir="t" state="o"/>
    <connection from="top1B4" to="top1B4.160.00" fromLane="0" toLane="0" via=":top1B4.160.00_0_0" dir="s" state="M"/>
    <connection from="top1B4" to="top1B4.160.00" fromLane="1" toLane="1" via=":top1B4.160.00_0_1" dir="s" state="M"/>
    <connection from="top1B4" to="top1B4.160.00" fromLane="1" toLane="2" via=":top1B4.160.00_0_2" dir="s" state="M"/>
    <connection from="top1B4.160.00" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B4.160.00" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B4.160.00" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B4.160.00" to="B4C4" fromLane="2" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B4.160.00" to="B4top1" fromLane="2" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="t" state="o"/>
    <connection from="top2C4" to="top2C4.160.00" fromLane="0" toLane="0" via=":top2C4.160.00_0_0" dir="s" state="M"/>
    <connection from="top2C4" to="top2C4.160.00" fromLane="1" toLane="1" via=":top2C4.160.00_0_1" dir="s" state="M"/>
    <connection from="top2C4" to="top2C4.160.00" fromLane="1" toLane="2" via=":top2C4.160.00_0_2" dir="s" state="M"/>
    <connection from="top2C4.160.00" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C4.160.00" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C4.160.00" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C4.160.00" to="C4D4" fromLane="2" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C4.160.00" to="C4top2" fromLane="2" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="t" state="o"/>
    <connection from="top3D4" to="top3D4.160.00" fromLane="0" toLane="0" via=":top3D4.160.00_0_0" dir="s" state="M"/>
    <connection from="top3D4" to="top3D4.160.00" fromLane="1" toLane="1" via=":top3D4.160.00_0_1" dir="s" state="M"/>
    <connection from="top3D4" to="top3D4.160.00" fromLane="1" toLane="2" via=":top3D4.160.00_0_2" dir="s" state="M"/>
    <connection from="top3D4.160.00" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D4.160.00" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D4.160.00" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D4.160.00" to="D4E4" fromLane="2" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D4.160.00" to="D4top3" fromLane="2" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="t" state="o"/>
    <connection from="top4E4" to="top4E4.160.00" fromLane="0" toLane="0" via=":top4E4.160.00_0_0" dir="s" state="M"/>
    <connection from="top4E4" to="top4E4.160.00" fromLane="1" toLane="1" via=":top4E4.160.00_0_1" dir="s" state="M"/>
    <connection from="top4E4" to="top4E4.160.00" fromLane="1" toLane="2" via=":top4E4.160.00_0_2" dir="s" state="M"/>
    <connection from="top4E4.160.00" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E4.160.00" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E4.160.00" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="top4E4.160.00" to="E4right4" fromLane="2" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E4.160.00" to="E4top4" fromLane="2" toLane="1" via=":E4_4_0" tl="E4" linkIndex="4" dir="t" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_20_0" dir="l" state="m"/>
    <connection from=":A0_20" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" via=":A0_21_0" dir="t" state="m"/>
    <connection from=":A0_21" to="A0A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_5" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_8" to="A0bottom0" fromLane="0" toLane="1" via=":A0_22_0" dir="l" state="m"/>
    <connection from=":A0_22" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_9" to="A0B0" fromLane="0" toLane="1" via=":A0_23_0" dir="t" state="m"/>
    <connection from=":A0_23" to="A0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0left0" fromLane="0" toLane="1" via=":A0_24_0" dir="l" state="m"/>
    <connection from=":A0_24" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_14" to="A0bottom0" fromLane="0" toLane="1" via=":A0_25_0" dir="t" state="m"/>
    <connection from=":A0_25" to="A0bottom0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_16" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_18" to="A0A1" fromLane="0" toLane="1" via=":A0_26_0" dir="l" state="m"/>
    <connection from=":A0_26" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_19" to="A0left0" fromLane="0" toLane="1" via=":A0_27_0" dir="t" state="m"/>
    <connection from=":A0_27" to="A0left0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0A1.160.00_0" to="A0A1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.160.00_0" to="A0A1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.160.00_0" to="A0A1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.160.00_0" to="A0B0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.160.00_0" to="A0B0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.160.00_0" to="A0B0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_20_0" dir="l" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" via=":A1_21_0" dir="t" state="m"/>
    <connection from=":A1_21" to="A1A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="1" via=":A1_22_0" dir="l" state="m"/>
    <connection from=":A1_22" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" via=":A1_23_0" dir="t" state="m"/>
    <connection from=":A1_23" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1left1" fromLane="0" toLane="1" via=":A1_24_0" dir="l" state="m"/>
    <connection from=":A1_24" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_14" to="A1A0" fromLane="0" toLane="1" via=":A1_25_0" dir="t" state="m"/>
    <connection from=":A1_25" to="A1A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_15" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_18" to="A1A2" fromLane="0" toLane="1" via=":A1_26_0" dir="l" state="m"/>
    <connection from=":A1_26" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_19" to="A1left1" fromLane="0" toLane="1" via=":A1_27_0" dir="t" state="m"/>
    <connection from=":A1_27" to="A1left1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1A0.160.00_0" to="A1A0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A0.160.00_0" to="A1A0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A0.160.00_0" to="A1A0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1A2.160.00_0" to="A1A2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A2.160.00_0" to="A1A2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.160.00_0" to="A1A2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.160.00_0" to="A1B1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.160.00_0" to="A1B1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.160.00_0" to="A1B1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_20_0" dir="l" state="m"/>
    <connection from=":A2_20" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="1" via=":A2_21_0" dir="t" state="m"/>
    <connection from=":A2_21" to="A2A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_6" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_6" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_8" to="A2A1" fromLane="0" toLane="1" via=":A2_22_0" dir="l" state="m"/>
    <connection from=":A2_22" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" via=":A2_23_0" dir="t" state="m"/>
    <connection from=":A2_23" to="A2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2left2" fromLane="0" toLane="1" via=":A2_24_0" dir="l" state="m"/>
    <connection from=":A2_24" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_14" to="A2A1" fromLane="0" toLane="1" via=":A2_25_0" dir="t" state="m"/>
    <connection from=":A2_25" to="A2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_15" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_16" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_18" to="A2A3" fromLane="0" toLane="1" via=":A2_26_0" dir="l" state="m"/>
    <connection from=":A2_26" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_19" to="A2left2" fromLane="0" toLane="1" via=":A2_27_0" dir="t" state="m"/>
    <connection from=":A2_27" to="A2left2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2A1.160.00_0" to="A2A1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A1.160.00_0" to="A2A1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A1.160.00_0" to="A2A1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2A3.160.00_0" to="A2A3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A3.160.00_0" to="A2A3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A3.160.00_0" to="A2A3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2B2.160.00_0" to="A2B2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2B2.160.00_0" to="A2B2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2B2.160.00_0" to="A2B2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="1" via=":A3_20_0" dir="l" state="m"/>
    <connection from=":A3_20" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="1" via=":A3_21_0" dir="t" state="m"/>
    <connection from=":A3_21" to="A3A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_6" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_6" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_8" to="A3A2" fromLane="0" toLane="1" via=":A3_22_0" dir="l" state="m"/>
    <connection from=":A3_22" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" via=":A3_23_0" dir="t" state="m"/>
    <connection from=":A3_23" to="A3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3left3" fromLane="0" toLane="1" via=":A3_24_0" dir="l" state="m"/>
    <connection from=":A3_24" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_14" to="A3A2" fromLane="0" toLane="1" via=":A3_25_0" dir="t" state="m"/>
    <connection from=":A3_25" to="A3A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_15" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_16" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_18" to="A3A4" fromLane="0" toLane="1" via=":A3_26_0" dir="l" state="m"/>
    <connection from=":A3_26" to="A3A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_19" to="A3left3" fromLane="0" toLane="1" via=":A3_27_0" dir="t" state="m"/>
    <connection from=":A3_27" to="A3left3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3A2.160.00_0" to="A3A2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3A2.160.00_0" to="A3A2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3A2.160.00_0" to="A3A2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3A4.160.00_0" to="A3A4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3A4.160.00_0" to="A3A4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3A4.160.00_0" to="A3A4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3B3.160.00_0" to="A3B3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3B3.160.00_0" to="A3B3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3B3.160.00_0" to="A3B3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="1" via=":A4_20_0" dir="l" state="m"/>
    <connection from=":A4_20" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_4" to="A4top0" fromLane="0" toLane="1" via=":A4_21_0" dir="t" state="m"/>
    <connection from=":A4_21" to="A4top0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_5" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_6" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_6" to="A4left4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_8" to="A4A3" fromLane="0" toLane="1" via=":A4_22_0" dir="l" state="m"/>
    <connection from=":A4_22" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_9" to="A4B4" fromLane="0" toLane="1" via=":A4_23_0" dir="t" state="m"/>
    <connection from=":A4_23" to="A4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_10" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_13" to="A4left4" fromLane="0" toLane="1" via=":A4_24_0" dir="l" state="m"/>
    <connection from=":A4_24" to="A4left4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_14" to="A4A3" fromLane="0" toLane="1" via=":A4_25_0" dir="t" state="m"/>
    <connection from=":A4_25" to="A4A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_15" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_16" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_16" to="A4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_18" to="A4top0" fromLane="0" toLane="1" via=":A4_26_0" dir="l" state="m"/>
    <connection from=":A4_26" to="A4top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_19" to="A4left4" fromLane="0" toLane="1" via=":A4_27_0" dir="t" state="m"/>
    <connection from=":A4_27" to="A4left4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4A3.160.00_0" to="A4A3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4A3.160.00_0" to="A4A3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4A3.160.00_0" to="A4A3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A4B4.160.00_0" to="A4B4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4B4.160.00_0" to="A4B4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4B4.160.00_0" to="A4B4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_20_0" dir="l" state="m"/>
    <connection from=":B0_20" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_21_0" dir="t" state="m"/>
    <connection from=":B0_21" to="B0B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_6" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0bottom1" fromLane="0" toLane="1" via=":B0_22_0" dir="l" state="m"/>
    <connection from=":B0_22" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_9" to="B0C0" fromLane="0" toLane="1" via=":B0_23_0" dir="t" state="m"/>
    <connection from=":B0_23" to="B0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0A0" fromLane="0" toLane="1" via=":B0_24_0" dir="l" state="m"/>
    <connection from=":B0_24" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_14" to="B0bottom1" fromLane="0" toLane="1" via=":B0_25_0" dir="t" state="m"/>
    <connection from=":B0_25" to="B0bottom1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_16" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_18" to="B0B1" fromLane="0" toLane="1" via=":B0_26_0" dir="l" state="m"/>
    <connection from=":B0_26" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_19" to="B0A0" fromLane="0" toLane="1" via=":B0_27_0" dir="t" state="m"/>
    <connection from=":B0_27" to="B0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0A0.160.00_0" to="B0A0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.160.00_0" to="B0A0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0A0.160.00_0" to="B0A0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0B1.160.00_0" to="B0B1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.160.00_0" to="B0B1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.160.00_0" to="B0B1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0C0.160.00_0" to="B0C0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.160.00_0" to="B0C0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.160.00_0" to="B0C0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_21_0" dir="t" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" via=":B1_23_0" dir="t" state="m"/>
    <connection from=":B1_23" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_14" to="B1B0" fromLane="0" toLane="1" via=":B1_25_0" dir="t" state="m"/>
    <connection from=":B1_25" to="B1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" via=":B1_27_0" dir="t" state="m"/>
    <connection from=":B1_27" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1A1.160.00_0" to="B1A1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.160.00_0" to="B1A1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.160.00_0" to="B1A1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.160.00_0" to="B1B0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.160.00_0" to="B1B0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.160.00_0" to="B1B0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B2.160.00_0" to="B1B2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.160.00_0" to="B1B2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.160.00_0" to="B1B2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.160.00_0" to="B1C1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.160.00_0" to="B1C1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.160.00_0" to="B1C1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="1" via=":B2_24_0" dir="l" state="m"/>
    <connection from=":B2_24" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" via=":B2_25_0" dir="t" state="m"/>
    <connection from=":B2_25" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" via=":B2_26_0" dir="l" state="m"/>
    <connection from=":B2_26" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_19" to="B2A2" fromLane="0" toLane="1" via=":B2_27_0" dir="t" state="m"/>
    <connection from=":B2_27" to="B2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2A2.160.00_0" to="B2A2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A2.160.00_0" to="B2A2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2A2.160.00_0" to="B2A2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B1.160.00_0" to="B2B1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.160.00_0" to="B2B1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.160.00_0" to="B2B1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B3.160.00_0" to="B2B3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B3.160.00_0" to="B2B3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B3.160.00_0" to="B2B3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2C2.160.00_0" to="B2C2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.160.00_0" to="B2C2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.160.00_0" to="B2C2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="l" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" via=":B3_21_0" dir="t" state="m"/>
    <connection from=":B3_21" to="B3B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="l" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="1" via=":B3_23_0" dir="t" state="m"/>
    <connection from=":B3_23" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3A3" fromLane="0" toLane="1" via=":B3_24_0" dir="l" state="m"/>
    <connection from=":B3_24" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_14" to="B3B2" fromLane="0" toLane="1" via=":B3_25_0" dir="t" state="m"/>
    <connection from=":B3_25" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" via=":B3_26_0" dir="l" state="m"/>
    <connection from=":B3_26" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_19" to="B3A3" fromLane="0" toLane="1" via=":B3_27_0" dir="t" state="m"/>
    <connection from=":B3_27" to="B3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3A3.160.00_0" to="B3A3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3A3.160.00_0" to="B3A3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3A3.160.00_0" to="B3A3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3B2.160.00_0" to="B3B2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B2.160.00_0" to="B3B2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.160.00_0" to="B3B2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3B4.160.00_0" to="B3B4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B4.160.00_0" to="B3B4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B4.160.00_0" to="B3B4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3C3.160.00_0" to="B3C3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3C3.160.00_0" to="B3C3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3C3.160.00_0" to="B3C3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_20_0" dir="l" state="m"/>
    <connection from=":B4_20" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4top1" fromLane="0" toLane="1" via=":B4_21_0" dir="t" state="m"/>
    <connection from=":B4_21" to="B4top1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_5" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" via=":B4_22_0" dir="l" state="m"/>
    <connection from=":B4_22" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_9" to="B4C4" fromLane="0" toLane="1" via=":B4_23_0" dir="t" state="m"/>
    <connection from=":B4_23" to="B4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4A4" fromLane="0" toLane="1" via=":B4_24_0" dir="l" state="m"/>
    <connection from=":B4_24" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_14" to="B4B3" fromLane="0" toLane="1" via=":B4_25_0" dir="t" state="m"/>
    <connection from=":B4_25" to="B4B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_18" to="B4top1" fromLane="0" toLane="1" via=":B4_26_0" dir="l" state="m"/>
    <connection from=":B4_26" to="B4top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_19" to="B4A4" fromLane="0" toLane="1" via=":B4_27_0" dir="t" state="m"/>
    <connection from=":B4_27" to="B4A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4A4.160.00_0" to="B4A4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4A4.160.00_0" to="B4A4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4A4.160.00_0" to="B4A4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4B3.160.00_0" to="B4B3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4B3.160.00_0" to="B4B3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4B3.160.00_0" to="B4B3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4C4.160.00_0" to="B4C4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4C4.160.00_0" to="B4C4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4C4.160.00_0" to="B4C4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_20_0" dir="l" state="m"/>
    <connection from=":C0_20" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" via=":C0_21_0" dir="t" state="m"/>
    <connection from=":C0_21" to="C0C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_6" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0bottom2" fromLane="0" toLane="1" via=":C0_22_0" dir="l" state="m"/>
    <connection from=":C0_22" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_9" to="C0D0" fromLane="0" toLane="1" via=":C0_23_0" dir="t" state="m"/>
    <connection from=":C0_23" to="C0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0B0" fromLane="0" toLane="1" via=":C0_24_0" dir="l" state="m"/>
    <connection from=":C0_24" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_14" to="C0bottom2" fromLane="0" toLane="1" via=":C0_25_0" dir="t" state="m"/>
    <connection from=":C0_25" to="C0bottom2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_16" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_18" to="C0C1" fromLane="0" toLane="1" via=":C0_26_0" dir="l" state="m"/>
    <connection from=":C0_26" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_19" to="C0B0" fromLane="0" toLane="1" via=":C0_27_0" dir="t" state="m"/>
    <connection from=":C0_27" to="C0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0B0.160.00_0" to="C0B0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.160.00_0" to="C0B0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0B0.160.00_0" to="C0B0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0C1.160.00_0" to="C0C1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.160.00_0" to="C0C1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.160.00_0" to="C0C1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0D0.160.00_0" to="C0D0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0D0.160.00_0" to="C0D0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0D0.160.00_0" to="C0D0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="t" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" via=":C1_23_0" dir="t" state="m"/>
    <connection from=":C1_23" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_14" to="C1C0" fromLane="0" toLane="1" via=":C1_25_0" dir="t" state="m"/>
    <connection from=":C1_25" to="C1C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" via=":C1_26_0" dir="l" state="m"/>
    <connection from=":C1_26" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" via=":C1_27_0" dir="t" state="m"/>
    <connection from=":C1_27" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1B1.160.00_0" to="C1B1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.160.00_0" to="C1B1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.160.00_0" to="C1B1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C0.160.00_0" to="C1C0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C0.160.00_0" to="C1C0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C0.160.00_0" to="C1C0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C2.160.00_0" to="C1C2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.160.00_0" to="C1C2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.160.00_0" to="C1C2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1D1.160.00_0" to="C1D1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1D1.160.00_0" to="C1D1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1D1.160.00_0" to="C1D1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" via=":C2_25_0" dir="t" state="m"/>
    <connection from=":C2_25" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" via=":C2_26_0" dir="l" state="m"/>
    <connection from=":C2_26" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" via=":C2_27_0" dir="t" state="m"/>
    <connection from=":C2_27" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2B2.160.00_0" to="C2B2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.160.00_0" to="C2B2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2B2.160.00_0" to="C2B2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C1.160.00_0" to="C2C1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.160.00_0" to="C2C1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.160.00_0" to="C2C1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C3.160.00_0" to="C2C3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C3.160.00_0" to="C2C3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C3.160.00_0" to="C2C3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2D2.160.00_0" to="C2D2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2D2.160.00_0" to="C2D2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2D2.160.00_0" to="C2D2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="l" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" via=":C3_21_0" dir="t" state="m"/>
    <connection from=":C3_21" to="C3C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="l" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="1" via=":C3_23_0" dir="t" state="m"/>
    <connection from=":C3_23" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="1" via=":C3_24_0" dir="l" state="m"/>
    <connection from=":C3_24" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" via=":C3_25_0" dir="t" state="m"/>
    <connection from=":C3_25" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" via=":C3_26_0" dir="l" state="m"/>
    <connection from=":C3_26" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_19" to="C3B3" fromLane="0" toLane="1" via=":C3_27_0" dir="t" state="m"/>
    <connection from=":C3_27" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3B3.160.00_0" to="C3B3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3B3.160.00_0" to="C3B3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3B3.160.00_0" to="C3B3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3C2.160.00_0" to="C3C2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C2.160.00_0" to="C3C2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C2.160.00_0" to="C3C2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3C4.160.00_0" to="C3C4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C4.160.00_0" to="C3C4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C4.160.00_0" to="C3C4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3D3.160.00_0" to="C3D3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3D3.160.00_0" to="C3D3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3D3.160.00_0" to="C3D3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_20_0" dir="l" state="m"/>
    <connection from=":C4_20" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4top2" fromLane="0" toLane="1" via=":C4_21_0" dir="t" state="m"/>
    <connection from=":C4_21" to="C4top2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_5" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="1" via=":C4_22_0" dir="l" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_9" to="C4D4" fromLane="0" toLane="1" via=":C4_23_0" dir="t" state="m"/>
    <connection from=":C4_23" to="C4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="1" via=":C4_24_0" dir="l" state="m"/>
    <connection from=":C4_24" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="1" via=":C4_25_0" dir="t" state="m"/>
    <connection from=":C4_25" to="C4C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_18" to="C4top2" fromLane="0" toLane="1" via=":C4_26_0" dir="l" state="m"/>
    <connection from=":C4_26" to="C4top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_19" to="C4B4" fromLane="0" toLane="1" via=":C4_27_0" dir="t" state="m"/>
    <connection from=":C4_27" to="C4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4B4.160.00_0" to="C4B4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4B4.160.00_0" to="C4B4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4B4.160.00_0" to="C4B4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4C3.160.00_0" to="C4C3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4C3.160.00_0" to="C4C3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4C3.160.00_0" to="C4C3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4D4.160.00_0" to="C4D4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4D4.160.00_0" to="C4D4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4D4.160.00_0" to="C4D4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_20_0" dir="l" state="m"/>
    <connection from=":D0_20" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" via=":D0_21_0" dir="t" state="m"/>
    <connection from=":D0_21" to="D0D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_6" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_6" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0bottom3" fromLane="0" toLane="1" via=":D0_22_0" dir="l" state="m"/>
    <connection from=":D0_22" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_9" to="D0E0" fromLane="0" toLane="1" via=":D0_23_0" dir="t" state="m"/>
    <connection from=":D0_23" to="D0E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_13" to="D0C0" fromLane="0" toLane="1" via=":D0_24_0" dir="l" state="m"/>
    <connection from=":D0_24" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_14" to="D0bottom3" fromLane="0" toLane="1" via=":D0_25_0" dir="t" state="m"/>
    <connection from=":D0_25" to="D0bottom3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_16" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_18" to="D0D1" fromLane="0" toLane="1" via=":D0_26_0" dir="l" state="m"/>
    <connection from=":D0_26" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_19" to="D0C0" fromLane="0" toLane="1" via=":D0_27_0" dir="t" state="m"/>
    <connection from=":D0_27" to="D0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0C0.160.00_0" to="D0C0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.160.00_0" to="D0C0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0C0.160.00_0" to="D0C0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0D1.160.00_0" to="D0D1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0D1.160.00_0" to="D0D1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0D1.160.00_0" to="D0D1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0E0.160.00_0" to="D0E0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0E0.160.00_0" to="D0E0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0E0.160.00_0" to="D0E0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="l" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="t" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="l" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_9" to="D1E1" fromLane="0" toLane="1" via=":D1_23_0" dir="t" state="m"/>
    <connection from=":D1_23" to="D1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="1" via=":D1_24_0" dir="l" state="m"/>
    <connection from=":D1_24" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_14" to="D1D0" fromLane="0" toLane="1" via=":D1_25_0" dir="t" state="m"/>
    <connection from=":D1_25" to="D1D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" via=":D1_26_0" dir="l" state="m"/>
    <connection from=":D1_26" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="1" via=":D1_27_0" dir="t" state="m"/>
    <connection from=":D1_27" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1C1.160.00_0" to="D1C1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.160.00_0" to="D1C1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1C1.160.00_0" to="D1C1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D0.160.00_0" to="D1D0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D0.160.00_0" to="D1D0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D0.160.00_0" to="D1D0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D2.160.00_0" to="D1D2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D2.160.00_0" to="D1D2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D2.160.00_0" to="D1D2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1E1.160.00_0" to="D1E1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1E1.160.00_0" to="D1E1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1E1.160.00_0" to="D1E1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="l" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_21_0" dir="t" state="m"/>
    <connection from=":D2_21" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="l" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_9" to="D2E2" fromLane="0" toLane="1" via=":D2_23_0" dir="t" state="m"/>
    <connection from=":D2_23" to="D2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="1" via=":D2_24_0" dir="l" state="m"/>
    <connection from=":D2_24" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_14" to="D2D1" fromLane="0" toLane="1" via=":D2_25_0" dir="t" state="m"/>
    <connection from=":D2_25" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" via=":D2_26_0" dir="l" state="m"/>
    <connection from=":D2_26" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_19" to="D2C2" fromLane="0" toLane="1" via=":D2_27_0" dir="t" state="m"/>
    <connection from=":D2_27" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2C2.160.00_0" to="D2C2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2C2.160.00_0" to="D2C2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2C2.160.00_0" to="D2C2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2D1.160.00_0" to="D2D1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D1.160.00_0" to="D2D1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D1.160.00_0" to="D2D1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2D3.160.00_0" to="D2D3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D3.160.00_0" to="D2D3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D3.160.00_0" to="D2D3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2E2.160.00_0" to="D2E2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2E2.160.00_0" to="D2E2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2E2.160.00_0" to="D2E2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_20_0" dir="l" state="m"/>
    <connection from=":D3_20" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="t" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="l" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_9" to="D3E3" fromLane="0" toLane="1" via=":D3_23_0" dir="t" state="m"/>
    <connection from=":D3_23" to="D3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3C3" fromLane="0" toLane="1" via=":D3_24_0" dir="l" state="m"/>
    <connection from=":D3_24" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_14" to="D3D2" fromLane="0" toLane="1" via=":D3_25_0" dir="t" state="m"/>
    <connection from=":D3_25" to="D3D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" via=":D3_26_0" dir="l" state="m"/>
    <connection from=":D3_26" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_19" to="D3C3" fromLane="0" toLane="1" via=":D3_27_0" dir="t" state="m"/>
    <connection from=":D3_27" to="D3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3C3.160.00_0" to="D3C3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3C3.160.00_0" to="D3C3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3C3.160.00_0" to="D3C3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3D2.160.00_0" to="D3D2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3D2.160.00_0" to="D3D2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3D2.160.00_0" to="D3D2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3D4.160.00_0" to="D3D4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3D4.160.00_0" to="D3D4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3D4.160.00_0" to="D3D4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3E3.160.00_0" to="D3E3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3E3.160.00_0" to="D3E3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3E3.160.00_0" to="D3E3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_20_0" dir="l" state="m"/>
    <connection from=":D4_20" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4top3" fromLane="0" toLane="1" via=":D4_21_0" dir="t" state="m"/>
    <connection from=":D4_21" to="D4top3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_5" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="1" via=":D4_22_0" dir="l" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_9" to="D4E4" fromLane="0" toLane="1" via=":D4_23_0" dir="t" state="m"/>
    <connection from=":D4_23" to="D4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4C4" fromLane="0" toLane="1" via=":D4_24_0" dir="l" state="m"/>
    <connection from=":D4_24" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_14" to="D4D3" fromLane="0" toLane="1" via=":D4_25_0" dir="t" state="m"/>
    <connection from=":D4_25" to="D4D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_15" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_18" to="D4top3" fromLane="0" toLane="1" via=":D4_26_0" dir="l" state="m"/>
    <connection from=":D4_26" to="D4top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_19" to="D4C4" fromLane="0" toLane="1" via=":D4_27_0" dir="t" state="m"/>
    <connection from=":D4_27" to="D4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4C4.160.00_0" to="D4C4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4C4.160.00_0" to="D4C4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4C4.160.00_0" to="D4C4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D4D3.160.00_0" to="D4D3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4D3.160.00_0" to="D4D3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4D3.160.00_0" to="D4D3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D4E4.160.00_0" to="D4E4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4E4.160.00_0" to="D4E4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4E4.160.00_0" to="D4E4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_20_0" dir="l" state="m"/>
    <connection from=":E0_20" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="1" via=":E0_21_0" dir="t" state="m"/>
    <connection from=":E0_21" to="E0E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_6" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_6" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_8" to="E0bottom4" fromLane="0" toLane="1" via=":E0_22_0" dir="l" state="m"/>
    <connection from=":E0_22" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_9" to="E0right0" fromLane="0" toLane="1" via=":E0_23_0" dir="t" state="m"/>
    <connection from=":E0_23" to="E0right0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_10" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_13" to="E0D0" fromLane="0" toLane="1" via=":E0_24_0" dir="l" state="m"/>
    <connection from=":E0_24" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_14" to="E0bottom4" fromLane="0" toLane="1" via=":E0_25_0" dir="t" state="m"/>
    <connection from=":E0_25" to="E0bottom4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_15" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_16" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_18" to="E0E1" fromLane="0" toLane="1" via=":E0_26_0" dir="l" state="m"/>
    <connection from=":E0_26" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_19" to="E0D0" fromLane="0" toLane="1" via=":E0_27_0" dir="t" state="m"/>
    <connection from=":E0_27" to="E0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0D0.160.00_0" to="E0D0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0D0.160.00_0" to="E0D0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0D0.160.00_0" to="E0D0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0E1.160.00_0" to="E0E1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0E1.160.00_0" to="E0E1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0E1.160.00_0" to="E0E1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_20_0" dir="l" state="m"/>
    <connection from=":E1_20" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="1" via=":E1_21_0" dir="t" state="m"/>
    <connection from=":E1_21" to="E1E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="1" via=":E1_22_0" dir="l" state="m"/>
    <connection from=":E1_22" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_9" to="E1right1" fromLane="0" toLane="1" via=":E1_23_0" dir="t" state="m"/>
    <connection from=":E1_23" to="E1right1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_10" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_13" to="E1D1" fromLane="0" toLane="1" via=":E1_24_0" dir="l" state="m"/>
    <connection from=":E1_24" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_14" to="E1E0" fromLane="0" toLane="1" via=":E1_25_0" dir="t" state="m"/>
    <connection from=":E1_25" to="E1E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_15" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_16" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_18" to="E1E2" fromLane="0" toLane="1" via=":E1_26_0" dir="l" state="m"/>
    <connection from=":E1_26" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_19" to="E1D1" fromLane="0" toLane="1" via=":E1_27_0" dir="t" state="m"/>
    <connection from=":E1_27" to="E1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1D1.160.00_0" to="E1D1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1D1.160.00_0" to="E1D1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1D1.160.00_0" to="E1D1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1E0.160.00_0" to="E1E0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1E0.160.00_0" to="E1E0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1E0.160.00_0" to="E1E0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1E2.160.00_0" to="E1E2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1E2.160.00_0" to="E1E2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1E2.160.00_0" to="E1E2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_20_0" dir="l" state="m"/>
    <connection from=":E2_20" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="1" via=":E2_21_0" dir="t" state="m"/>
    <connection from=":E2_21" to="E2E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_8" to="E2E1" fromLane="0" toLane="1" via=":E2_22_0" dir="l" state="m"/>
    <connection from=":E2_22" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_9" to="E2right2" fromLane="0" toLane="1" via=":E2_23_0" dir="t" state="m"/>
    <connection from=":E2_23" to="E2right2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_10" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_13" to="E2D2" fromLane="0" toLane="1" via=":E2_24_0" dir="l" state="m"/>
    <connection from=":E2_24" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_14" to="E2E1" fromLane="0" toLane="1" via=":E2_25_0" dir="t" state="m"/>
    <connection from=":E2_25" to="E2E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_15" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_16" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_18" to="E2E3" fromLane="0" toLane="1" via=":E2_26_0" dir="l" state="m"/>
    <connection from=":E2_26" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_19" to="E2D2" fromLane="0" toLane="1" via=":E2_27_0" dir="t" state="m"/>
    <connection from=":E2_27" to="E2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2D2.160.00_0" to="E2D2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2D2.160.00_0" to="E2D2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2D2.160.00_0" to="E2D2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E2E1.160.00_0" to="E2E1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2E1.160.00_0" to="E2E1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2E1.160.00_0" to="E2E1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E2E3.160.00_0" to="E2E3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2E3.160.00_0" to="E2E3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2E3.160.00_0" to="E2E3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3right3" fromLane="0" toLane="1" via=":E3_20_0" dir="l" state="m"/>
    <connection from=":E3_20" to="E3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="1" via=":E3_21_0" dir="t" state="m"/>
    <connection from=":E3_21" to="E3E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_5" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="0" toLane="1" via=":E3_22_0" dir="l" state="m"/>
    <connection from=":E3_22" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_9" to="E3right3" fromLane="0" toLane="1" via=":E3_23_0" dir="t" state="m"/>
    <connection from=":E3_23" to="E3right3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_10" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_13" to="E3D3" fromLane="0" toLane="1" via=":E3_24_0" dir="l" state="m"/>
    <connection from=":E3_24" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_14" to="E3E2" fromLane="0" toLane="1" via=":E3_25_0" dir="t" state="m"/>
    <connection from=":E3_25" to="E3E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_15" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_16" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_16" to="E3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_18" to="E3E4" fromLane="0" toLane="1" via=":E3_26_0" dir="l" state="m"/>
    <connection from=":E3_26" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_19" to="E3D3" fromLane="0" toLane="1" via=":E3_27_0" dir="t" state="m"/>
    <connection from=":E3_27" to="E3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3D3.160.00_0" to="E3D3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3D3.160.00_0" to="E3D3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3D3.160.00_0" to="E3D3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E3E2.160.00_0" to="E3E2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3E2.160.00_0" to="E3E2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3E2.160.00_0" to="E3E2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E3E4.160.00_0" to="E3E4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3E4.160.00_0" to="E3E4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3E4.160.00_0" to="E3E4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4right4" fromLane="0" toLane="1" via=":E4_20_0" dir="l" state="m"/>
    <connection from=":E4_20" to="E4right4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4top4" fromLane="0" toLane="1" via=":E4_21_0" dir="t" state="m"/>
    <connection from=":E4_21" to="E4top4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_5" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_8" to="E4E3" fromLane="0" toLane="1" via=":E4_22_0" dir="l" state="m"/>
    <connection from=":E4_22" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_9" to="E4right4" fromLane="0" toLane="1" via=":E4_23_0" dir="t" state="m"/>
    <connection from=":E4_23" to="E4right4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_10" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_13" to="E4D4" fromLane="0" toLane="1" via=":E4_24_0" dir="l" state="m"/>
    <connection from=":E4_24" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_14" to="E4E3" fromLane="0" toLane="1" via=":E4_25_0" dir="t" state="m"/>
    <connection from=":E4_25" to="E4E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_15" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_16" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_16" to="E4right4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_18" to="E4top4" fromLane="0" toLane="1" via=":E4_26_0" dir="l" state="m"/>
    <connection from=":E4_26" to="E4top4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_19" to="E4D4" fromLane="0" toLane="1" via=":E4_27_0" dir="t" state="m"/>
    <connection from=":E4_27" to="E4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4D4.160.00_0" to="E4D4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4D4.160.00_0" to="E4D4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4D4.160.00_0" to="E4D4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E4E3.160.00_0" to="E4E3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4E3.160.00_0" to="E4E3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4E3.160.00_0" to="E4E3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom0_0" to="bottom0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom0A0.160.00_0" to="bottom0A0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.160.00_0" to="bottom0A0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.160.00_0" to="bottom0A0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom1_0" to="bottom1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom1B0.160.00_0" to="bottom1B0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.160.00_0" to="bottom1B0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.160.00_0" to="bottom1B0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom2_0" to="bottom2C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom2C0.160.00_0" to="bottom2C0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom2C0.160.00_0" to="bottom2C0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom2C0.160.00_0" to="bottom2C0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom3_0" to="bottom3D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom3D0.160.00_0" to="bottom3D0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom3D0.160.00_0" to="bottom3D0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom3D0.160.00_0" to="bottom3D0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom4_0" to="bottom4E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom4E0.160.00_0" to="bottom4E0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom4E0.160.00_0" to="bottom4E0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom4E0.160.00_0" to="bottom4E0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left0_0" to="left0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left0A0.160.00_0" to="left0A0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.160.00_0" to="left0A0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.160.00_0" to="left0A0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left1_0" to="left1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left1A1.160.00_0" to="left1A1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left1A1.160.00_0" to="left1A1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left1A1.160.00_0" to="left1A1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left2_0" to="left2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left2A2.160.00_0" to="left2A2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left2A2.160.00_0" to="left2A2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left2A2.160.00_0" to="left2A2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left3_0" to="left3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left3A3.160.00_0" to="left3A3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left3A3.160.00_0" to="left3A3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left3A3.160.00_0" to="left3A3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left4_0" to="left4A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left4A4.160.00_0" to="left4A4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left4A4.160.00_0" to="left4A4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left4A4.160.00_0" to="left4A4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right0_0" to="right0E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right0E0.160.00_0" to="right0E0.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0E0.160.00_0" to="right0E0.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0E0.160.00_0" to="right0E0.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right1_0" to="right1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right1E1.160.00_0" to="right1E1.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right1E1.160.00_0" to="right1E1.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right1E1.160.00_0" to="right1E1.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right2_0" to="right2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right2E2.160.00_0" to="right2E2.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right2E2.160.00_0" to="right2E2.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right2E2.160.00_0" to="right2E2.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right3_0" to="right3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right3E3.160.00_0" to="right3E3.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right3E3.160.00_0" to="right3E3.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right3E3.160.00_0" to="right3E3.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right4_0" to="right4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right4E4.160.00_0" to="right4E4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right4E4.160.00_0" to="right4E4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right4E4.160.00_0" to="right4E4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top0_0" to="top0A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top0A4.160.00_0" to="top0A4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A4.160.00_0" to="top0A4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A4.160.00_0" to="top0A4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top1_0" to="top1B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top1B4.160.00_0" to="top1B4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B4.160.00_0" to="top1B4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B4.160.00_0" to="top1B4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top2_0" to="top2C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top2C4.160.00_0" to="top2C4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top2C4.160.00_0" to="top2C4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top2C4.160.00_0" to="top2C4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top3_0" to="top3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top3D4.160.00_0" to="top3D4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top3D4.160.00_0" to="top3D4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top3D4.160.00_0" to="top3D4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top4_0" to="top4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top4E4.160.00_0" to="top4E4.160.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top4E4.160.00_0" to="top4E4.160.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top4E4.160.00_0" to="top4E4.160.00" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
