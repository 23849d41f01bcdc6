<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-11T23:57:35.670138+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/arterial.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/arterial.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/arterial.net.xml"/>
    </output>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <random_number>
        <seed value="42"/>
    </random_number>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,250.00" convBoundary="0.00,0.00,1200.00,500.00" origBoundary="0.00,-250.00,1200.00,250.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="1200.00,248.40 1201.20,249.20 1201.60,250.00 1201.20,250.80 1200.00,251.60"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="495.20,263.60 494.85,261.15 493.80,259.40 492.05,258.35 489.60,258.00"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="11.11" length="27.20" shape="495.20,263.60 495.20,236.40"/>
        <lane id=":J1_1_1" index="1" speed="11.11" length="27.20" shape="498.40,263.60 498.40,236.40"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="9.84" length="6.30" shape="498.40,263.60 499.11,257.34"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="3.65" length="1.44" shape="498.40,263.60 499.20,262.40"/>
    </edge>
    <edge id=":J1_22" function="internal">
        <lane id=":J1_22_0" index="0" speed="9.84" length="15.70" shape="499.11,257.34 499.15,256.95 501.40,252.20 505.15,249.35 510.40,248.40"/>
    </edge>
    <edge id=":J1_23" function="internal">
        <lane id=":J1_23_0" index="0" speed="3.65" length="3.23" shape="499.20,262.40 500.00,262.00 500.80,262.40 501.60,263.60"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="6.51" length="9.03" shape="510.40,258.00 507.95,258.35 506.20,259.40 505.15,261.15 504.80,263.60"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="13.89" length="20.80" shape="510.40,258.00 489.60,258.00"/>
        <lane id=":J1_6_1" index="1" speed="13.89" length="20.80" shape="510.40,254.80 489.60,254.80"/>
        <lane id=":J1_6_2" index="2" speed="13.89" length="20.80" shape="510.40,251.60 489.60,251.60"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="9.84" length="4.01" shape="510.40,251.60 506.45,250.89"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="3.65" length="1.44" shape="510.40,251.60 509.20,250.80"/>
    </edge>
    <edge id=":J1_24" function="internal">
        <lane id=":J1_24_0" index="0" speed="9.84" length="17.98" shape="506.45,250.89 505.15,250.65 501.40,247.80 499.15,243.05 498.40,236.40"/>
    </edge>
    <edge id=":J1_25" function="internal">
        <lane id=":J1_25_0" index="0" speed="3.65" length="3.23" shape="509.20,250.80 508.80,250.00 509.20,249.20 510.40,248.40"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="6.51" length="9.03" shape="504.80,236.40 505.15,238.85 506.20,240.60 507.95,241.65 510.40,242.00"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="11.11" length="27.20" shape="504.80,236.40 504.80,263.60"/>
        <lane id=":J1_12_1" index="1" speed="11.11" length="27.20" shape="501.60,236.40 501.60,263.60"/>
    </edge>
    <edge id=":J1_14" function="internal">
        <lane id=":J1_14_0" index="0" speed="9.84" length="6.30" shape="501.60,236.40 500.89,242.66"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="3.65" length="1.44" shape="501.60,236.40 500.80,237.60"/>
    </edge>
    <edge id=":J1_26" function="internal">
        <lane id=":J1_26_0" index="0" speed="9.84" length="15.70" shape="500.89,242.66 500.85,243.05 498.60,247.80 494.85,250.65 489.60,251.60"/>
    </edge>
    <edge id=":J1_27" function="internal">
        <lane id=":J1_27_0" index="0" speed="3.65" length="3.23" shape="500.80,237.60 500.00,238.00 499.20,237.60 498.40,236.40"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="6.51" length="9.03" shape="489.60,242.00 492.05,241.65 493.80,240.60 494.85,238.85 495.20,236.40"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="13.89" length="20.80" shape="489.60,242.00 510.40,242.00"/>
        <lane id=":J1_17_1" index="1" speed="13.89" length="20.80" shape="489.60,245.20 510.40,245.20"/>
        <lane id=":J1_17_2" index="2" speed="13.89" length="20.80" shape="489.60,248.40 510.40,248.40"/>
    </edge>
    <edge id=":J1_20" function="internal">
        <lane id=":J1_20_0" index="0" speed="9.84" length="4.01" shape="489.60,248.40 493.55,249.11"/>
    </edge>
    <edge id=":J1_21" function="internal">
        <lane id=":J1_21_0" index="0" speed="3.65" length="1.44" shape="489.60,248.40 490.80,249.20"/>
    </edge>
    <edge id=":J1_28" function="internal">
        <lane id=":J1_28_0" index="0" speed="9.84" length="17.98" shape="493.55,249.11 494.85,249.35 498.60,252.20 500.85,256.95 501.60,263.60"/>
    </edge>
    <edge id=":J1_29" function="internal">
        <lane id=":J1_29_0" index="0" speed="3.65" length="3.23" shape="490.80,249.20 491.20,250.00 490.80,250.80 489.60,251.60"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="895.20,263.60 894.85,261.15 893.80,259.40 892.05,258.35 889.60,258.00"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="11.11" length="27.20" shape="895.20,263.60 895.20,236.40"/>
        <lane id=":J2_1_1" index="1" speed="11.11" length="27.20" shape="898.40,263.60 898.40,236.40"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="9.84" length="6.30" shape="898.40,263.60 899.11,257.34"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="3.65" length="1.44" shape="898.40,263.60 899.20,262.40"/>
    </edge>
    <edge id=":J2_22" function="internal">
        <lane id=":J2_22_0" index="0" speed="9.84" length="15.70" shape="899.11,257.34 899.15,256.95 901.40,252.20 905.15,249.35 910.40,248.40"/>
    </edge>
    <edge id=":J2_23" function="internal">
        <lane id=":J2_23_0" index="0" speed="3.65" length="3.23" shape="899.20,262.40 900.00,262.00 900.80,262.40 901.60,263.60"/>
    </edge>
    <edge id=":J2_5" function="internal">
        <lane id=":J2_5_0" index="0" speed="6.51" length="9.03" shape="910.40,258.00 907.95,258.35 906.20,259.40 905.15,261.15 904.80,263.60"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="13.89" length="20.80" shape="910.40,258.00 889.60,258.00"/>
        <lane id=":J2_6_1" index="1" speed="13.89" length="20.80" shape="910.40,254.80 889.60,254.80"/>
        <lane id=":J2_6_2" index="2" speed="13.89" length="20.80" shape="910.40,251.60 889.60,251.60"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="9.84" length="4.01" shape="910.40,251.60 906.45,250.89"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="3.65" length="1.44" shape="910.40,251.60 909.20,250.80"/>
    </edge>
    <edge id=":J2_24" function="internal">
        <lane id=":J2_24_0" index="0" speed="9.84" length="17.98" shape="906.45,250.89 905.15,250.65 901.40,247.80 899.15,243.05 898.40,236.40"/>
    </edge>
    <edge id=":J2_25" function="internal">
        <lane id=":J2_25_0" index="0" speed="3.65" length="3.23" shape="909.20,250.80 908.80,250.00 909.20,249.20 910.40,248.40"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="6.51" length="9.03" shape="904.80,236.40 905.15,238.85 906.20,240.60 907.95,241.65 910.40,242.00"/>
    </edge>
    <edge id=":J2_12" function="internal">
        <lane id=":J2_12_0" index="0" speed="11.11" length="27.20" shape="904.80,236.40 904.80,263.60"/>
        <lane id=":J2_12_1" index="1" speed="11.11" length="27.20" shape="901.60,236.40 901.60,263.60"/>
    </edge>
    <edge id=":J2_14" function="internal">
        <lane id=":J2_14_0" index="0" speed="9.84" length="6.30" shape="901.60,236.40 900.89,242.66"/>
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="3.65" length="1.44" shape="901.60,236.40 900.80,237.60"/>
    </edge>
    <edge id=":J2_26" function="internal">
        <lane id=":J2_26_0" index="0" speed="9.84" length="15.70" shape="900.89,242.66 900.85,243.05 898.60,247.80 894.85,250.65 889.60,251.60"/>
    </edge>
    <edge id=":J2_27" function="internal">
        <lane id=":J2_27_0" index="0" speed="3.65" length="3.23" shape="900.80,237.60 900.00,238.00 899.20,237.60 898.40,236.40"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="6.51" length="9.03" shape="889.60,242.00 892.05,241.65 893.80,240.60 894.85,238.85 895.20,236.40"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="13.89" length="20.80" shape="889.60,242.00 910.40,242.00"/>
        <lane id=":J2_17_1" index="1" speed="13.89" length="20.80" shape="889.60,245.20 910.40,245.20"/>
        <lane id=":J2_17_2" index="2" speed="13.89" length="20.80" shape="889.60,248.40 910.40,248.40"/>
    </edge>
    <edge id=":J2_20" function="internal">
        <lane id=":J2_20_0" index="0" speed="9.84" length="4.01" shape="889.60,248.40 893.55,249.11"/>
    </edge>
    <edge id=":J2_21" function="internal">
        <lane id=":J2_21_0" index="0" speed="3.65" length="1.44" shape="889.60,248.40 890.80,249.20"/>
    </edge>
    <edge id=":J2_28" function="internal">
        <lane id=":J2_28_0" index="0" speed="9.84" length="17.98" shape="893.55,249.11 894.85,249.35 898.60,252.20 900.85,256.95 901.60,263.60"/>
    </edge>
    <edge id=":J2_29" function="internal">
        <lane id=":J2_29_0" index="0" speed="3.65" length="3.23" shape="890.80,249.20 891.20,250.00 890.80,250.80 889.60,251.60"/>
    </edge>
    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="3.65" length="4.67" shape="501.60,500.00 500.80,501.20 500.00,501.60 499.20,501.20 498.40,500.00"/>
    </edge>
    <edge id=":N2_0" function="internal">
        <lane id=":N2_0_0" index="0" speed="3.65" length="4.67" shape="901.60,500.00 900.80,501.20 900.00,501.60 899.20,501.20 898.40,500.00"/>
    </edge>
    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="3.65" length="4.67" shape="498.40,0.00 499.20,-1.20 500.00,-1.60 500.80,-1.20 501.60,0.00"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="3.65" length="4.67" shape="898.40,0.00 899.20,-1.20 900.00,-1.60 900.80,-1.20 901.60,0.00"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="3.65" length="4.67" shape="0.00,251.60 -1.20,250.80 -1.60,250.00 -1.20,249.20 0.00,248.40"/>
    </edge>

    <edge id="E_J2" from="E" to="J2" priority="-1">
        <lane id="E_J2_0" index="0" speed="13.89" length="289.60" shape="1200.00,258.00 910.40,258.00"/>
        <lane id="E_J2_1" index="1" speed="13.89" length="289.60" shape="1200.00,254.80 910.40,254.80"/>
        <lane id="E_J2_2" index="2" speed="13.89" length="289.60" shape="1200.00,251.60 910.40,251.60"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J2" priority="-1">
        <lane id="J1_J2_0" index="0" speed="13.89" length="379.20" shape="510.40,242.00 889.60,242.00"/>
        <lane id="J1_J2_1" index="1" speed="13.89" length="379.20" shape="510.40,245.20 889.60,245.20"/>
        <lane id="J1_J2_2" index="2" speed="13.89" length="379.20" shape="510.40,248.40 889.60,248.40"/>
    </edge>
    <edge id="J1_N1" from="J1" to="N1" priority="-1">
        <lane id="J1_N1_0" index="0" speed="11.11" length="236.40" shape="504.80,263.60 504.80,500.00"/>
        <lane id="J1_N1_1" index="1" speed="11.11" length="236.40" shape="501.60,263.60 501.60,500.00"/>
    </edge>
    <edge id="J1_S1" from="J1" to="S1" priority="-1">
        <lane id="J1_S1_0" index="0" speed="11.11" length="236.40" shape="495.20,236.40 495.20,0.00"/>
        <lane id="J1_S1_1" index="1" speed="11.11" length="236.40" shape="498.40,236.40 498.40,0.00"/>
    </edge>
    <edge id="J1_W" from="J1" to="W" priority="-1">
        <lane id="J1_W_0" index="0" speed="13.89" length="489.60" shape="489.60,258.00 0.00,258.00"/>
        <lane id="J1_W_1" index="1" speed="13.89" length="489.60" shape="489.60,254.80 0.00,254.80"/>
        <lane id="J1_W_2" index="2" speed="13.89" length="489.60" shape="489.60,251.60 0.00,251.60"/>
    </edge>
    <edge id="J2_E" from="J2" to="E" priority="-1">
        <lane id="J2_E_0" index="0" speed="13.89" length="289.60" shape="910.40,242.00 1200.00,242.00"/>
        <lane id="J2_E_1" index="1" speed="13.89" length="289.60" shape="910.40,245.20 1200.00,245.20"/>
        <lane id="J2_E_2" index="2" speed="13.89" length="289.60" shape="910.40,248.40 1200.00,248.40"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J1" priority="-1">
        <lane id="J2_J1_0" index="0" speed="13.89" length="379.20" shape="889.60,258.00 510.40,258.00"/>
        <lane id="J2_J1_1" index="1" speed="13.89" length="379.20" shape="889.60,254.80 510.40,254.80"/>
        <lane id="J2_J1_2" index="2" speed="13.89" length="379.20" shape="889.60,251.60 510.40,251.60"/>
    </edge>
    <edge id="J2_N2" from="J2" to="N2" priority="-1">
        <lane id="J2_N2_0" index="0" speed="11.11" length="236.40" shape="904.80,263.60 904.80,500.00"/>
        <lane id="J2_N2_1" index="1" speed="11.11" length="236.40" shape="901.60,263.60 901.60,500.00"/>
    </edge>
    <edge id="J2_S2" from="J2" to="S2" priority="-1">
        <lane id="J2_S2_0" index="0" speed="11.11" length="236.40" shape="895.20,236.40 895.20,0.00"/>
        <lane id="J2_S2_1" index="1" speed="11.11" length="236.40" shape="898.40,236.40 898.40,0.00"/>
    </edge>
    <edge id="N1_J1" from="N1" to="J1" priority="-1">
        <lane id="N1_J1_0" index="0" speed="11.11" length="236.40" shape="495.20,500.00 495.20,263.60"/>
        <lane id="N1_J1_1" index="1" speed="11.11" length="236.40" shape="498.40,500.00 498.40,263.60"/>
    </edge>
    <edge id="N2_J2" from="N2" to="J2" priority="-1">
        <lane id="N2_J2_0" index="0" speed="11.11" length="236.40" shape="895.20,500.00 895.20,263.60"/>
        <lane id="N2_J2_1" index="1" speed="11.11" length="236.40" shape="898.40,500.00 898.40,263.60"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="-1">
        <lane id="S1_J1_0" index="0" speed="11.11" length="236.40" shape="504.80,0.00 504.80,236.40"/>
        <lane id="S1_J1_1" index="1" speed="11.11" length="236.40" shape="501.60,0.00 501.60,236.40"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="-1">
        <lane id="S2_J2_0" index="0" speed="11.11" length="236.40" shape="904.80,0.00 904.80,236.40"/>
        <lane id="S2_J2_1" index="1" speed="11.11" length="236.40" shape="901.60,0.00 901.60,236.40"/>
    </edge>
    <edge id="W_J1" from="W" to="J1" priority="-1">
        <lane id="W_J1_0" index="0" speed="13.89" length="489.60" shape="0.00,242.00 489.60,242.00"/>
        <lane id="W_J1_1" index="1" speed="13.89" length="489.60" shape="0.00,245.20 489.60,245.20"/>
        <lane id="W_J1_2" index="2" speed="13.89" length="489.60" shape="0.00,248.40 489.60,248.40"/>
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGGggrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyy"/>
        <phase duration="42" state="GGGggrrrrrrGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGGggrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyy"/>
        <phase duration="42" state="GGGggrrrrrrGGGggrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrr"/>
    </tlLogic>

    <junction id="E" type="priority" x="1200.00" y="250.00" incLanes="J2_E_0 J2_E_1 J2_E_2" intLanes=":E_0_0" shape="1200.00,250.00 1200.00,240.40 1200.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="500.00" y="250.00" incLanes="N1_J1_0 N1_J1_1 J2_J1_0 J2_J1_1 J2_J1_2 S1_J1_0 S1_J1_1 W_J1_0 W_J1_1 W_J1_2" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_22_0 :J1_23_0 :J1_5_0 :J1_6_0 :J1_6_1 :J1_6_2 :J1_24_0 :J1_25_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_26_0 :J1_27_0 :J1_16_0 :J1_17_0 :J1_17_1 :J1_17_2 :J1_28_0 :J1_29_0" shape="493.60,263.60 506.40,263.60 506.84,261.38 507.40,260.60 508.18,260.04 509.18,259.71 510.40,259.60 510.40,240.40 508.18,239.96 507.40,239.40 506.84,238.62 506.51,237.62 506.40,236.40 493.60,236.40 493.16,238.62 492.60,239.40 491.82,239.96 490.82,240.29 489.60,240.40 489.60,259.60 491.82,260.04 492.60,260.60 493.16,261.38 493.49,262.38">
        <request index="0"  response="0000000000000111000000" foes="0000000000000111000000" cont="0"/>
        <request index="1"  response="0111110000001111000000" foes="0111111100001111000000" cont="0"/>
        <request index="2"  response="0111110000001111000000" foes="0111111100001111000000" cont="0"/>
        <request index="3"  response="0111100011001111000000" foes="0111100011011111000000" cont="1"/>
        <request index="4"  response="0100000011000000000000" foes="0100000011000000000000" cont="1"/>
        <request index="5"  response="0000000000000000000000" foes="0000000011000000000000" cont="0"/>
        <request index="6"  response="0000000000000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="7"  response="0000000000000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="8"  response="0000000100000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="9"  response="0011100100000000001000" foes="0011101111000000001110" cont="1"/>
        <request index="10" response="0011100000000000001000" foes="0011100000000000001000" cont="1"/>
        <request index="11" response="0011100000000000000000" foes="0011100000000000000000" cont="0"/>
        <request index="12" response="0111100000001111100000" foes="0111100000001111111000" cont="0"/>
        <request index="13" response="0111100000001111100000" foes="0111100000001111111000" cont="0"/>
        <request index="14" response="0111100000001111000110" foes="1111100000001111000110" cont="1"/>
        <request index="15" response="0000000000001000000110" foes="0000000000001000000110" cont="1"/>
        <request index="16" response="0000000000000000000000" foes="0000000000000000000110" cont="0"/>
        <request index="17" response="0000000100000000000000" foes="0000000111111000001110" cont="0"/>
        <request index="18" response="0000000100000000000000" foes="0000000111111000001110" cont="0"/>
        <request index="19" response="0000000100000000001000" foes="0000000111111000001110" cont="0"/>
        <request index="20" response="0000000100000111001000" foes="0000000111000111011110" cont="1"/>
        <request index="21" response="0000000100000111000000" foes="0000000100000111000000" cont="1"/>
    </junction>
    <junction id="J2" type="traffic_light" x="900.00" y="250.00" incLanes="N2_J2_0 N2_J2_1 E_J2_0 E_J2_1 E_J2_2 S2_J2_0 S2_J2_1 J1_J2_0 J1_J2_1 J1_J2_2" intLanes=":J2_0_0 :J2_1_0 :J2_1_1 :J2_22_0 :J2_23_0 :J2_5_0 :J2_6_0 :J2_6_1 :J2_6_2 :J2_24_0 :J2_25_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_26_0 :J2_27_0 :J2_16_0 :J2_17_0 :J2_17_1 :J2_17_2 :J2_28_0 :J2_29_0" shape="893.60,263.60 906.40,263.60 906.84,261.38 907.40,260.60 908.18,260.04 909.18,259.71 910.40,259.60 910.40,240.40 908.18,239.96 907.40,239.40 906.84,238.62 906.51,237.62 906.40,236.40 893.60,236.40 893.16,238.62 892.60,239.40 891.82,239.96 890.82,240.29 889.60,240.40 889.60,259.60 891.82,260.04 892.60,260.60 893.16,261.38 893.49,262.38">
        <request index="0"  response="0000000000000111000000" foes="0000000000000111000000" cont="0"/>
        <request index="1"  response="0111110000001111000000" foes="0111111100001111000000" cont="0"/>
        <request index="2"  response="0111110000001111000000" foes="0111111100001111000000" cont="0"/>
        <request index="3"  response="0111100011001111000000" foes="0111100011011111000000" cont="1"/>
        <request index="4"  response="0100000011000000000000" foes="0100000011000000000000" cont="1"/>
        <request index="5"  response="0000000000000000000000" foes="0000000011000000000000" cont="0"/>
        <request index="6"  response="0000000000000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="7"  response="0000000000000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="8"  response="0000000100000000001000" foes="1100000111000000001111" cont="0"/>
        <request index="9"  response="0011100100000000001000" foes="0011101111000000001110" cont="1"/>
        <request index="10" response="0011100000000000001000" foes="0011100000000000001000" cont="1"/>
        <request index="11" response="0011100000000000000000" foes="0011100000000000000000" cont="0"/>
        <request index="12" response="0111100000001111100000" foes="0111100000001111111000" cont="0"/>
        <request index="13" response="0111100000001111100000" foes="0111100000001111111000" cont="0"/>
        <request index="14" response="0111100000001111000110" foes="1111100000001111000110" cont="1"/>
        <request index="15" response="0000000000001000000110" foes="0000000000001000000110" cont="1"/>
        <request index="16" response="0000000000000000000000" foes="0000000000000000000110" cont="0"/>
        <request index="17" response="0000000100000000000000" foes="0000000111111000001110" cont="0"/>
        <request index="18" response="0000000100000000000000" foes="0000000111111000001110" cont="0"/>
        <request index="19" response="0000000100000000001000" foes="0000000111111000001110" cont="0"/>
        <request index="20" response="0000000100000111001000" foes="0000000111000111011110" cont="1"/>
        <request index="21" response="0000000100000111000000" foes="0000000100000111000000" cont="1"/>
    </junction>
    <junction id="N1" type="priority" x="500.00" y="500.00" incLanes="J1_N1_0 J1_N1_1" intLanes=":N1_0_0" shape="500.00,500.00 506.40,500.00 500.00,500.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N2" type="priority" x="900.00" y="500.00" incLanes="J2_N2_0 J2_N2_1" intLanes=":N2_0_0" shape="900.00,500.00 906.40,500.00 900.00,500.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S1" type="priority" x="500.00" y="0.00" incLanes="J1_S1_0 J1_S1_1" intLanes=":S1_0_0" shape="500.00,0.00 493.60,0.00 500.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S2" type="priority" x="900.00" y="0.00" incLanes="J2_S2_0 J2_S2_1" intLanes=":S2_0_0" shape="900.00,0.00 893.60,0.00 900.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="250.00" incLanes="J1_W_0 J1_W_1 J1_W_2" intLanes=":W_0_0" shape="0.00,250.00 0.00,259.60 0.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":J1_22_0" type="internal" x="499.11" y="257.34" incLanes=":J1_3_0 S1_J1_0 S1_J1_1" intLanes=":J1_6_0 :J1_6_1 :J1_6_2 :J1_9_0 :J1_10_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_17_0 :J1_17_1 :J1_17_2 :J1_20_0"/>
    <junction id=":J1_23_0" type="internal" x="499.20" y="262.40" incLanes=":J1_4_0 J2_J1_0 S1_J1_0 S1_J1_1 W_J1_2" intLanes=":J1_5_0 :J1_12_0 :J1_12_1 :J1_20_0"/>
    <junction id=":J1_24_0" type="internal" x="506.45" y="250.89" incLanes=":J1_9_0 W_J1_0 W_J1_1 W_J1_2" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_12_0 :J1_12_1 :J1_14_0 :J1_15_0 :J1_16_0 :J1_17_0 :J1_17_1 :J1_17_2"/>
    <junction id=":J1_25_0" type="internal" x="509.20" y="250.80" incLanes=":J1_10_0 N1_J1_1 S1_J1_0 W_J1_0 W_J1_1 W_J1_2" intLanes=":J1_3_0 :J1_11_0 :J1_17_0 :J1_17_1 :J1_17_2"/>
    <junction id=":J1_26_0" type="internal" x="500.89" y="242.66" incLanes=":J1_14_0 N1_J1_0 N1_J1_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1 :J1_6_0 :J1_6_1 :J1_6_2 :J1_9_0 :J1_17_0 :J1_17_1 :J1_17_2 :J1_20_0 :J1_21_0"/>
    <junction id=":J1_27_0" type="internal" x="500.80" y="237.60" incLanes=":J1_15_0 J2_J1_2 N1_J1_0 N1_J1_1 W_J1_0" intLanes=":J1_1_0 :J1_1_1 :J1_9_0 :J1_16_0"/>
    <junction id=":J1_28_0" type="internal" x="493.55" y="249.11" incLanes=":J1_20_0 J2_J1_0 J2_J1_1 J2_J1_2" intLanes=":J1_1_0 :J1_1_1 :J1_3_0 :J1_4_0 :J1_5_0 :J1_6_0 :J1_6_1 :J1_6_2 :J1_12_0 :J1_12_1 :J1_14_0"/>
    <junction id=":J1_29_0" type="internal" x="490.80" y="249.20" incLanes=":J1_21_0 J2_J1_0 J2_J1_1 J2_J1_2 N1_J1_0 S1_J1_1" intLanes=":J1_0_0 :J1_6_0 :J1_6_1 :J1_6_2 :J1_14_0"/>
    <junction id=":J2_22_0" type="internal" x="899.11" y="257.34" incLanes=":J2_3_0 S2_J2_0 S2_J2_1" intLanes=":J2_6_0 :J2_6_1 :J2_6_2 :J2_9_0 :J2_10_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_17_0 :J2_17_1 :J2_17_2 :J2_20_0"/>
    <junction id=":J2_23_0" type="internal" x="899.20" y="262.40" incLanes=":J2_4_0 E_J2_0 J1_J2_2 S2_J2_0 S2_J2_1" intLanes=":J2_5_0 :J2_12_0 :J2_12_1 :J2_20_0"/>
    <junction id=":J2_24_0" type="internal" x="906.45" y="250.89" incLanes=":J2_9_0 J1_J2_0 J1_J2_1 J1_J2_2" intLanes=":J2_1_0 :J2_1_1 :J2_3_0 :J2_12_0 :J2_12_1 :J2_14_0 :J2_15_0 :J2_16_0 :J2_17_0 :J2_17_1 :J2_17_2"/>
    <junction id=":J2_25_0" type="internal" x="909.20" y="250.80" incLanes=":J2_10_0 J1_J2_0 J1_J2_1 J1_J2_2 N2_J2_1 S2_J2_0" intLanes=":J2_3_0 :J2_11_0 :J2_17_0 :J2_17_1 :J2_17_2"/>
    <junction id=":J2_26_0" type="internal" x="900.89" y="242.66" incLanes=":J2_14_0 N2_J2_0 N2_J2_1" intLanes=":J2_0_0 :J2_1_0 :J2_1_1 :J2_6_0 :J2_6_1 :J2_6_2 :J2_9_0 :J2_17_0 :J2_17_1 :J2_17_2 :J2_20_0 :J2_21_0"/>
    <junction id=":J2_27_0" type="internal" x="900.80" y="237.60" incLanes=":J2_15_0 E_J2_2 J1_J2_0 N2_J2_0 N2_J2_1" intLanes=":J2_1_0 :J2_1_1 :J2_9_0 :J2_16_0"/>
    <junction id=":J2_28_0" type="internal" x="893.55" y="249.11" incLanes=":J2_20_0 E_J2_0 E_J2_1 E_J2_2" intLanes=":J2_1_0 :J2_1_1 :J2_3_0 :J2_4_0 :J2_5_0 :J2_6_0 :J2_6_1 :J2_6_2 :J2_12_0 :J2_12_1 :J2_14_0"/>
    <junction id=":J2_29_0" type="internal" x="890.80" y="249.20" incLanes=":J2_21_0 E_J2_0 E_J2_1 E_J2_2 N2_J2_0 S2_J2_1" intLanes=":J2_0_0 :J2_6_0 :J2_6_1 :J2_6_2 :J2_14_0"/>

    <connection from="E_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_5_0" tl="J2" linkIndex="5" dir="r" state="O"/>
    <connection from="E_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_6_0" tl="J2" linkIndex="6" dir="s" state="O"/>
    <connection from="E_J2" to="J2_J1" fromLane="1" toLane="1" via=":J2_6_1" tl="J2" linkIndex="7" dir="s" state="O"/>
    <connection from="E_J2" to="J2_J1" fromLane="2" toLane="2" via=":J2_6_2" tl="J2" linkIndex="8" dir="s" state="O"/>
    <connection from="E_J2" to="J2_S2" fromLane="2" toLane="1" via=":J2_9_0" tl="J2" linkIndex="9" dir="l" state="o"/>
    <connection from="E_J2" to="J2_E" fromLane="2" toLane="2" via=":J2_10_0" tl="J2" linkIndex="10" dir="t" state="o"/>
    <connection from="J1_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_16_0" tl="J2" linkIndex="16" dir="r" state="O"/>
    <connection from="J1_J2" to="J2_E" fromLane="0" toLane="0" via=":J2_17_0" tl="J2" linkIndex="17" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_E" fromLane="1" toLane="1" via=":J2_17_1" tl="J2" linkIndex="18" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_E" fromLane="2" toLane="2" via=":J2_17_2" tl="J2" linkIndex="19" dir="s" state="O"/>
    <connection from="J1_J2" to="J2_N2" fromLane="2" toLane="1" via=":J2_20_0" tl="J2" linkIndex="20" dir="l" state="o"/>
    <connection from="J1_J2" to="J2_J1" fromLane="2" toLane="2" via=":J2_21_0" tl="J2" linkIndex="21" dir="t" state="o"/>
    <connection from="J1_N1" to="N1_J1" fromLane="1" toLane="1" via=":N1_0_0" dir="t" state="M"/>
    <connection from="J1_S1" to="S1_J1" fromLane="1" toLane="1" via=":S1_0_0" dir="t" state="M"/>
    <connection from="J1_W" to="W_J1" fromLane="2" toLane="2" via=":W_0_0" dir="t" state="M"/>
    <connection from="J2_E" to="E_J2" fromLane="2" toLane="2" via=":E_0_0" dir="t" state="M"/>
    <connection from="J2_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_5_0" tl="J1" linkIndex="5" dir="r" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_6_0" tl="J1" linkIndex="6" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="1" toLane="1" via=":J1_6_1" tl="J1" linkIndex="7" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_W" fromLane="2" toLane="2" via=":J1_6_2" tl="J1" linkIndex="8" dir="s" state="O"/>
    <connection from="J2_J1" to="J1_S1" fromLane="2" toLane="1" via=":J1_9_0" tl="J1" linkIndex="9" dir="l" state="o"/>
    <connection from="J2_J1" to="J1_J2" fromLane="2" toLane="2" via=":J1_10_0" tl="J1" linkIndex="10" dir="t" state="o"/>
    <connection from="J2_N2" to="N2_J2" fromLane="1" toLane="1" via=":N2_0_0" dir="t" state="M"/>
    <connection from="J2_S2" to="S2_J2" fromLane="1" toLane="1" via=":S2_0_0" dir="t" state="M"/>
    <connection from="N1_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J1" to="J1_S1" fromLane="1" toLane="1" via=":J1_1_1" tl="J1" linkIndex="2" dir="s" state="o"/>
    <connection from="N1_J1" to="J1_J2" fromLane="1" toLane="2" via=":J1_3_0" tl="J1" linkIndex="3" dir="l" state="o"/>
    <connection from="N1_J1" to="J1_N1" fromLane="1" toLane="1" via=":J1_4_0" tl="J1" linkIndex="4" dir="t" state="o"/>
    <connection from="N2_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J2" to="J2_S2" fromLane="1" toLane="1" via=":J2_1_1" tl="J2" linkIndex="2" dir="s" state="o"/>
    <connection from="N2_J2" to="J2_E" fromLane="1" toLane="2" via=":J2_3_0" tl="J2" linkIndex="3" dir="l" state="o"/>
    <connection from="N2_J2" to="J2_N2" fromLane="1" toLane="1" via=":J2_4_0" tl="J2" linkIndex="4" dir="t" state="o"/>
    <connection from="S1_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="r" state="o"/>
    <connection from="S1_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_12_0" tl="J1" linkIndex="12" dir="s" state="o"/>
    <connection from="S1_J1" to="J1_N1" fromLane="1" toLane="1" via=":J1_12_1" tl="J1" linkIndex="13" dir="s" state="o"/>
    <connection from="S1_J1" to="J1_W" fromLane="1" toLane="2" via=":J1_14_0" tl="J1" linkIndex="14" dir="l" state="o"/>
    <connection from="S1_J1" to="J1_S1" fromLane="1" toLane="1" via=":J1_15_0" tl="J1" linkIndex="15" dir="t" state="o"/>
    <connection from="S2_J2" to="J2_E" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="r" state="o"/>
    <connection from="S2_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_12_0" tl="J2" linkIndex="12" dir="s" state="o"/>
    <connection from="S2_J2" to="J2_N2" fromLane="1" toLane="1" via=":J2_12_1" tl="J2" linkIndex="13" dir="s" state="o"/>
    <connection from="S2_J2" to="J2_J1" fromLane="1" toLane="2" via=":J2_14_0" tl="J2" linkIndex="14" dir="l" state="o"/>
    <connection from="S2_J2" to="J2_S2" fromLane="1" toLane="1" via=":J2_15_0" tl="J2" linkIndex="15" dir="t" state="o"/>
    <connection from="W_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_16_0" tl="J1" linkIndex="16" dir="r" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_17_0" tl="J1" linkIndex="17" dir="s" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="1" toLane="1" via=":J1_17_1" tl="J1" linkIndex="18" dir="s" state="O"/>
    <connection from="W_J1" to="J1_J2" fromLane="2" toLane="2" via=":J1_17_2" tl="J1" linkIndex="19" dir="s" state="O"/>
    <connection from="W_J1" to="J1_N1" fromLane="2" toLane="1" via=":J1_20_0" tl="J1" linkIndex="20" dir="l" state="o"/>
    <connection from="W_J1" to="J1_W" fromLane="2" toLane="2" via=":J1_21_0" tl="J1" linkIndex="21" dir="t" state="o"/>

    <connection from=":E_0" to="E_J2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":J1_0" to="J1_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="J1_S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3" to="J1_J2" fromLane="0" toLane="2" via=":J1_22_0" dir="l" state="m"/>
    <connection from=":J1_22" to="J1_J2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_4" to="J1_N1" fromLane="0" toLane="1" via=":J1_23_0" dir="t" state="m"/>
    <connection from=":J1_23" to="J1_N1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J1_5" to="J1_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_6" to="J1_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_6" to="J1_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_6" to="J1_W" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_9" to="J1_S1" fromLane="0" toLane="1" via=":J1_24_0" dir="l" state="m"/>
    <connection from=":J1_24" to="J1_S1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_10" to="J1_J2" fromLane="0" toLane="2" via=":J1_25_0" dir="t" state="m"/>
    <connection from=":J1_25" to="J1_J2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":J1_11" to="J1_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_12" to="J1_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_12" to="J1_N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_14" to="J1_W" fromLane="0" toLane="2" via=":J1_26_0" dir="l" state="m"/>
    <connection from=":J1_26" to="J1_W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_15" to="J1_S1" fromLane="0" toLane="1" via=":J1_27_0" dir="t" state="m"/>
    <connection from=":J1_27" to="J1_S1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J1_16" to="J1_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_17" to="J1_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_17" to="J1_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_17" to="J1_J2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_20" to="J1_N1" fromLane="0" toLane="1" via=":J1_28_0" dir="l" state="m"/>
    <connection from=":J1_28" to="J1_N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_21" to="J1_W" fromLane="0" toLane="2" via=":J1_29_0" dir="t" state="m"/>
    <connection from=":J1_29" to="J1_W" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":J2_0" to="J2_J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1" to="J2_S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3" to="J2_E" fromLane="0" toLane="2" via=":J2_22_0" dir="l" state="m"/>
    <connection from=":J2_22" to="J2_E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_4" to="J2_N2" fromLane="0" toLane="1" via=":J2_23_0" dir="t" state="m"/>
    <connection from=":J2_23" to="J2_N2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J2_5" to="J2_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_6" to="J2_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_6" to="J2_J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_6" to="J2_J1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_9" to="J2_S2" fromLane="0" toLane="1" via=":J2_24_0" dir="l" state="m"/>
    <connection from=":J2_24" to="J2_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_10" to="J2_E" fromLane="0" toLane="2" via=":J2_25_0" dir="t" state="m"/>
    <connection from=":J2_25" to="J2_E" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":J2_11" to="J2_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_12" to="J2_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_12" to="J2_N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_14" to="J2_J1" fromLane="0" toLane="2" via=":J2_26_0" dir="l" state="m"/>
    <connection from=":J2_26" to="J2_J1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_15" to="J2_S2" fromLane="0" toLane="1" via=":J2_27_0" dir="t" state="m"/>
    <connection from=":J2_27" to="J2_S2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J2_16" to="J2_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_17" to="J2_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_17" to="J2_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_17" to="J2_E" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_20" to="J2_N2" fromLane="0" toLane="1" via=":J2_28_0" dir="l" state="m"/>
    <connection from=":J2_28" to="J2_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_21" to="J2_J1" fromLane="0" toLane="2" via=":J2_29_0" dir="t" state="m"/>
    <connection from=":J2_29" to="J2_J1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":N1_0" to="N1_J1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":N2_0" to="N2_J2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S1_0" to="S1_J1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S2_0" to="S2_J2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":W_0" to="W_J1" fromLane="0" toLane="2" dir="t" state="M"/>

</net>
