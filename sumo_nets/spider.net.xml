<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-11T23:57:35.912796+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="6"/>
        <spider.circle-number value="4"/>
        <spider.space-radius value="120"/>
    </spider_network>

    <output>
        <output-file value="/work/main/sumo_nets/spider.net.xml"/>
    </output>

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

    <location netOffset="480.00,415.69" convBoundary="0.00,0.00,960.00,831.38" origBoundary="-480.00,-415.69,480.00,415.69" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.67" length="9.24" shape="483.39,431.15 481.69,428.96 480.00,428.22 478.31,428.96 476.61,431.15"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="12.70" length="22.40" shape="483.39,431.15 479.92,426.49 475.69,423.16 470.69,421.16 464.91,420.49"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="30.17" shape="483.39,431.15 468.30,405.03"/>
        <lane id=":A1_2_1" index="1" speed="13.89" length="30.17" shape="486.16,429.55 471.07,403.43"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="6.15" shape="486.16,429.55 483.71,423.91"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.81" length="5.36" shape="486.16,429.55 484.11,424.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="3.65" length="1.44" shape="486.16,429.55 486.25,428.12"/>
    </edge>
    <edge id=":A1_42" function="internal">
        <lane id=":A1_42_0" index="0" speed="13.89" length="22.96" shape="483.71,423.91 483.16,422.62 482.15,415.69 483.16,408.76 486.16,401.83"/>
    </edge>
    <edge id=":A1_43" function="internal">
        <lane id=":A1_43_0" index="0" speed="8.81" length="19.01" shape="484.11,424.60 483.37,422.79 483.92,417.96 487.83,415.06 495.09,414.09"/>
    </edge>
    <edge id=":A1_44" function="internal">
        <lane id=":A1_44_0" index="0" speed="3.65" length="3.23" shape="486.25,428.12 486.74,427.37 487.64,427.32 488.93,427.96"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="5.67" length="9.24" shape="495.09,420.49 492.33,420.86 490.85,421.96 490.64,423.79 491.70,426.36"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="12.70" length="22.40" shape="495.09,420.49 489.31,421.16 484.31,423.16 480.08,426.49 476.61,431.15"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="30.17" shape="495.09,420.49 464.91,420.49"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="30.17" shape="495.09,417.29 464.91,417.29"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="13.89" length="6.15" shape="495.09,417.29 488.97,416.58"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.80" length="5.36" shape="495.09,417.29 489.77,416.58"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="3.65" length="1.44" shape="495.09,417.29 493.89,416.49"/>
    </edge>
    <edge id=":A1_45" function="internal">
        <lane id=":A1_45_0" index="0" speed="13.89" length="22.96" shape="488.97,416.58 487.58,416.42 481.08,413.82 475.57,409.49 471.07,403.43"/>
    </edge>
    <edge id=":A1_46" function="internal">
        <lane id=":A1_46_0" index="0" speed="8.80" length="19.01" shape="489.77,416.58 487.83,416.32 483.92,413.42 483.37,408.59 486.16,401.83"/>
    </edge>
    <edge id=":A1_47" function="internal">
        <lane id=":A1_47_0" index="0" speed="3.65" length="3.23" shape="493.89,416.49 493.49,415.69 493.89,414.89 495.09,414.09"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="5.67" length="9.24" shape="491.70,405.03 490.64,407.59 490.85,409.42 492.33,410.52 495.09,410.89"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="12.70" length="22.40" shape="491.70,405.03 489.39,410.36 488.62,415.69 489.39,421.02 491.70,426.36"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="13.89" length="30.17" shape="491.70,405.03 476.61,431.15"/>
        <lane id=":A1_16_1" index="1" speed="13.89" length="30.17" shape="488.93,403.43 473.84,429.55"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="13.89" length="6.15" shape="488.93,403.43 485.26,408.37"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="8.81" length="5.36" shape="488.93,403.43 485.66,407.67"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="3.65" length="1.44" shape="488.93,403.43 487.64,404.07"/>
    </edge>
    <edge id=":A1_48" function="internal">
        <lane id=":A1_48_0" index="0" speed="13.89" length="22.96" shape="485.26,408.37 484.43,409.49 478.92,413.82 472.42,416.42 464.91,417.29"/>
    </edge>
    <edge id=":A1_49" function="internal">
        <lane id=":A1_49_0" index="0" speed="8.81" length="19.01" shape="485.66,407.67 484.46,409.22 480.00,411.16 475.54,409.22 471.07,403.43"/>
    </edge>
    <edge id=":A1_50" function="internal">
        <lane id=":A1_50_0" index="0" speed="3.65" length="3.23" shape="487.64,404.07 486.74,404.01 486.25,403.27 486.16,401.83"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="5.67" length="9.24" shape="476.61,400.23 478.31,402.42 480.00,403.16 481.69,402.42 483.39,400.23"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="12.70" length="22.40" shape="476.61,400.23 480.08,404.89 484.31,408.22 489.31,410.22 495.09,410.89"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="13.89" length="30.17" shape="476.61,400.23 491.70,426.36"/>
        <lane id=":A1_23_1" index="1" speed="13.89" length="30.17" shape="473.84,401.83 488.93,427.96"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="13.89" length="6.16" shape="473.84,401.83 476.29,407.47"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="8.80" length="5.36" shape="473.84,401.83 475.89,406.78"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="3.65" length="1.44" shape="473.84,401.83 473.75,403.27"/>
    </edge>
    <edge id=":A1_51" function="internal">
        <lane id=":A1_51_0" index="0" speed="13.89" length="22.96" shape="476.29,407.47 476.84,408.76 477.85,415.69 476.84,422.62 473.84,429.55"/>
    </edge>
    <edge id=":A1_52" function="internal">
        <lane id=":A1_52_0" index="0" speed="8.80" length="19.01" shape="475.89,406.78 476.63,408.59 476.08,413.42 472.17,416.32 464.91,417.29"/>
    </edge>
    <edge id=":A1_53" function="internal">
        <lane id=":A1_53_0" index="0" speed="3.65" length="3.23" shape="473.75,403.27 473.26,404.01 472.36,404.07 471.07,403.43"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="5.67" length="9.24" shape="464.91,410.89 467.67,410.52 469.15,409.42 469.36,407.59 468.30,405.03"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="12.70" length="22.40" shape="464.91,410.89 470.69,410.22 475.69,408.22 479.92,404.89 483.39,400.23"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="13.89" length="30.17" shape="464.91,410.89 495.09,410.89"/>
        <lane id=":A1_30_1" index="1" speed="13.89" length="30.17" shape="464.91,414.09 495.09,414.09"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" speed="13.89" length="6.15" shape="464.91,414.09 471.03,414.80"/>
    </edge>
    <edge id=":A1_33" function="internal">
        <lane id=":A1_33_0" index="0" speed="8.81" length="5.36" shape="464.91,414.09 470.23,414.80"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" speed="3.65" length="1.44" shape="464.91,414.09 466.11,414.89"/>
    </edge>
    <edge id=":A1_54" function="internal">
        <lane id=":A1_54_0" index="0" speed="13.89" length="22.96" shape="471.03,414.80 472.42,414.96 478.92,417.56 484.43,421.89 488.93,427.96"/>
    </edge>
    <edge id=":A1_55" function="internal">
        <lane id=":A1_55_0" index="0" speed="8.81" length="19.01" shape="470.23,414.80 472.17,415.06 476.08,417.96 476.63,422.79 473.84,429.55"/>
    </edge>
    <edge id=":A1_56" function="internal">
        <lane id=":A1_56_0" index="0" speed="3.65" length="3.23" shape="466.11,414.89 466.51,415.69 466.11,416.49 464.91,417.29"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" speed="5.67" length="9.24" shape="468.30,426.36 469.36,423.79 469.15,421.96 467.67,420.86 464.91,420.49"/>
    </edge>
    <edge id=":A1_36" function="internal">
        <lane id=":A1_36_0" index="0" speed="12.70" length="22.40" shape="468.30,426.36 470.61,421.02 471.38,415.69 470.61,410.36 468.30,405.03"/>
    </edge>
    <edge id=":A1_37" function="internal">
        <lane id=":A1_37_0" index="0" speed="13.89" length="30.17" shape="468.30,426.36 483.39,400.23"/>
        <lane id=":A1_37_1" index="1" speed="13.89" length="30.17" shape="471.07,427.96 486.16,401.83"/>
    </edge>
    <edge id=":A1_39" function="internal">
        <lane id=":A1_39_0" index="0" speed="13.89" length="6.16" shape="471.07,427.96 474.74,423.01"/>
    </edge>
    <edge id=":A1_40" function="internal">
        <lane id=":A1_40_0" index="0" speed="8.80" length="5.36" shape="471.07,427.96 474.34,423.71"/>
    </edge>
    <edge id=":A1_41" function="internal">
        <lane id=":A1_41_0" index="0" speed="3.65" length="1.44" shape="471.07,427.96 472.36,427.32"/>
    </edge>
    <edge id=":A1_57" function="internal">
        <lane id=":A1_57_0" index="0" speed="13.89" length="22.96" shape="474.74,423.01 475.57,421.89 481.08,417.56 487.58,414.96 495.09,414.09"/>
    </edge>
    <edge id=":A1_58" function="internal">
        <lane id=":A1_58_0" index="0" speed="8.80" length="19.01" shape="474.34,423.71 475.54,422.16 480.00,420.22 484.46,422.16 488.93,427.96"/>
    </edge>
    <edge id=":A1_59" function="internal">
        <lane id=":A1_59_0" index="0" speed="3.65" length="3.23" shape="472.36,427.32 473.26,427.37 473.75,428.12 473.84,429.55"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.76" length="15.91" shape="607.70,420.49 605.16,421.16 602.46,423.16 599.62,426.49 596.61,431.15"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="22.78" shape="607.70,420.49 584.91,420.49"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="22.78" shape="607.70,417.29 584.91,417.29"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="12.74" length="3.61" shape="607.70,417.29 604.16,416.57"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" shape="607.70,417.29 606.50,416.49"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="12.74" length="18.95" shape="604.16,416.57 603.42,416.42 599.23,413.82 595.11,409.49 591.07,403.43"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="3.65" length="3.23" shape="606.50,416.49 606.10,415.69 606.50,414.89 607.70,414.09"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="10.76" length="15.91" shape="596.61,400.23 599.62,404.89 602.46,408.22 605.16,410.22 607.70,410.89"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="29.12" shape="593.84,401.83 596.84,408.76 597.85,415.69 596.85,422.62 593.84,429.55"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="8.80" length="8.98" shape="593.84,401.83 596.63,408.59 596.44,410.25"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="3.65" length="1.44" shape="593.84,401.83 593.75,403.27"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="8.80" length="15.38" shape="596.44,410.25 596.08,413.42 592.17,416.32 584.91,417.29"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="3.65" length="3.23" shape="593.75,403.27 593.26,404.01 592.36,404.07 591.07,403.43"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="5.67" length="9.24" shape="584.91,410.89 587.67,410.52 589.15,409.42 589.36,407.59 588.30,405.03"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="22.78" shape="584.91,410.89 607.70,410.89"/>
        <lane id=":B1_10_1" index="1" speed="13.89" length="22.78" shape="584.91,414.09 607.70,414.09"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.80" length="5.36" shape="584.91,414.09 590.23,414.80"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="3.65" length="1.44" shape="584.91,414.09 586.11,414.89"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="8.80" length="19.01" shape="590.23,414.80 592.17,415.06 596.08,417.96 596.63,422.79 593.84,429.55"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="3.65" length="3.23" shape="586.11,414.89 586.51,415.69 586.11,416.49 584.91,417.29"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="5.67" length="9.24" shape="588.30,426.35 589.36,423.79 589.15,421.96 587.67,420.86 584.91,420.49"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="12.70" length="22.40" shape="588.30,426.35 590.61,421.02 591.38,415.69 590.61,410.36 588.30,405.03"/>
        <lane id=":B1_15_1" index="1" speed="13.59" length="25.76" shape="591.07,427.95 593.73,421.82 594.61,415.69 593.73,409.56 591.07,403.43"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="12.74" length="3.89" shape="591.07,427.95 593.23,424.71"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="3.65" length="1.32" shape="591.07,427.95 592.26,427.37"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="12.74" length="18.66" shape="593.23,424.71 595.11,421.89 599.23,417.56 603.42,414.96 607.70,414.09"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="3.65" length="3.35" shape="592.26,427.37 592.37,427.31 593.26,427.37 593.75,428.11 593.84,429.55"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.76" length="15.91" shape="539.69,528.68 537.84,526.82 534.77,525.49 530.46,524.69 524.92,524.42"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="22.78" shape="539.69,528.68 528.30,508.95"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="22.78" shape="542.46,527.08 531.07,507.35"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="12.74" length="3.61" shape="542.46,527.08 541.31,523.66"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" shape="542.46,527.08 542.55,525.64"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="12.74" length="18.95" shape="541.31,523.66 541.08,522.95 541.23,518.02 542.92,512.29 546.16,505.76"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="3.23" shape="542.55,525.64 543.05,524.90 543.94,524.84 545.23,525.48"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="10.76" length="15.91" shape="551.70,508.95 549.16,513.89 547.70,518.02 547.31,521.35 548.00,523.88"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="29.12" shape="548.93,507.35 544.43,513.42 538.92,517.75 532.42,520.35 524.92,521.22"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="8.80" length="12.18" shape="548.93,507.35 544.46,513.15 540.00,515.09"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="3.65" length="1.44" shape="548.93,507.35 547.64,507.99"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="8.80" length="12.18" shape="540.00,515.09 535.54,513.15 531.07,507.35"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="547.64,507.99 546.74,507.94 546.25,507.19 546.16,505.76"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="5.67" length="9.24" shape="536.61,504.16 538.31,506.35 540.00,507.09 541.69,506.35 543.39,504.16"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="22.78" shape="536.61,504.16 548.00,523.88"/>
        <lane id=":B2_10_1" index="1" speed="13.89" length="22.78" shape="533.84,505.76 545.23,525.48"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.81" length="5.36" shape="533.84,505.76 535.89,510.71"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="3.65" length="1.44" shape="533.84,505.76 533.75,507.19"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="8.81" length="19.01" shape="535.89,510.71 536.63,512.52 536.08,517.35 532.17,520.25 524.92,521.22"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="533.75,507.19 533.26,507.94 532.36,507.99 531.07,507.35"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="5.67" length="9.24" shape="524.92,514.82 527.67,514.45 529.15,513.35 529.36,511.52 528.30,508.95"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="13.18" length="24.16" shape="524.92,514.82 532.25,514.25 538.23,512.55 542.87,509.72 546.16,505.76"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="12.74" length="3.89" shape="524.92,518.02 528.80,518.27"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="3.65" length="1.32" shape="524.92,518.02 526.02,518.75"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="12.74" length="18.66" shape="528.80,518.27 532.19,518.49 538.00,519.89 542.35,522.22 545.23,525.48"/>
    </edge>
    <edge id=":B2_25" function="internal">
        <lane id=":B2_25_0" index="0" speed="3.65" length="3.35" shape="526.02,518.75 526.12,518.82 526.52,519.62 526.12,520.42 524.92,521.22"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.76" length="15.91" shape="435.08,524.42 429.54,524.69 425.23,525.49 422.16,526.82 420.31,528.68"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="29.12" shape="435.08,521.22 427.58,520.35 421.08,517.75 415.57,513.42 411.07,507.35"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.81" length="12.18" shape="435.08,521.22 427.83,520.25 423.92,517.35"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="3.65" length="1.44" shape="435.08,521.22 433.88,520.42"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="8.81" length="12.18" shape="423.92,517.35 423.37,512.52 426.16,505.76"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="3.65" length="3.23" shape="433.88,520.42 433.48,519.62 433.88,518.82 435.08,518.02"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.67" length="9.24" shape="431.70,508.95 430.64,511.52 430.85,513.35 432.33,514.45 435.08,514.82"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="22.78" shape="431.70,508.95 420.31,528.68"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="22.78" shape="428.93,507.35 417.54,527.08"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="8.80" length="5.36" shape="428.93,507.35 425.66,511.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="3.65" length="1.44" shape="428.93,507.35 427.64,507.99"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="8.80" length="19.01" shape="425.66,511.60 424.46,513.15 420.00,515.09 415.54,513.15 411.07,507.35"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="3.65" length="3.23" shape="427.64,507.99 426.74,507.94 426.25,507.19 426.16,505.76"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="5.67" length="9.24" shape="416.61,504.16 418.31,506.35 420.00,507.09 421.69,506.35 423.39,504.16"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.18" length="24.16" shape="416.61,504.16 420.77,510.22 425.23,514.55 430.01,517.15 435.08,518.02"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="12.74" length="3.89" shape="413.84,505.76 415.57,509.24"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="3.65" length="1.32" shape="413.84,505.76 413.76,507.08"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="12.74" length="18.66" shape="415.57,509.24 417.08,512.29 418.77,518.02 418.92,522.95 417.54,527.08"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" speed="3.65" length="3.35" shape="413.76,507.08 413.75,507.19 413.26,507.94 412.36,507.99 411.07,507.35"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="10.76" length="15.91" shape="412.00,523.88 412.69,521.35 412.30,518.02 410.84,513.89 408.30,508.95"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="13.89" length="22.78" shape="412.00,523.88 423.39,504.16"/>
        <lane id=":B3_14_1" index="1" speed="13.89" length="22.78" shape="414.77,525.48 426.16,505.76"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="12.74" length="3.61" shape="414.77,525.48 417.16,522.78"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="3.65" length="1.44" shape="414.77,525.48 416.06,524.84"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="12.74" length="18.95" shape="417.16,522.78 417.65,522.22 422.00,519.89 427.81,518.49 435.08,518.02"/>
    </edge>
    <edge id=":B3_25" function="internal">
        <lane id=":B3_25_0" index="0" speed="3.65" length="3.23" shape="416.06,524.84 416.95,524.90 417.45,525.64 417.54,527.08"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.76" length="15.91" shape="363.39,431.15 360.38,426.49 357.54,423.16 354.84,421.16 352.30,420.49"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="32.48" shape="363.39,431.15 360.04,423.42 358.92,415.69 360.04,407.96 363.39,400.23"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="29.12" shape="366.16,429.55 363.15,422.62 362.15,415.69 363.16,408.76 366.16,401.83"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.80" length="8.98" shape="366.16,429.55 363.37,422.79 363.56,421.13"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="3.65" length="1.44" shape="366.16,429.55 366.25,428.11"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" speed="8.80" length="15.38" shape="363.56,421.13 363.92,417.96 367.83,415.06 375.09,414.09"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" speed="3.65" length="3.23" shape="366.25,428.11 366.74,427.37 367.63,427.31 368.93,427.95"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="5.67" length="9.24" shape="375.09,420.49 372.33,420.86 370.85,421.96 370.64,423.79 371.70,426.35"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.89" length="22.78" shape="375.09,420.49 352.30,420.49"/>
        <lane id=":B4_6_1" index="1" speed="13.89" length="22.78" shape="375.09,417.29 352.30,417.29"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.80" length="5.36" shape="375.09,417.29 369.77,416.58"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="3.65" length="1.44" shape="375.09,417.29 373.89,416.49"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" speed="8.80" length="19.01" shape="369.77,416.58 367.83,416.32 363.92,413.42 363.37,408.59 366.16,401.83"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" speed="3.65" length="3.23" shape="373.89,416.49 373.49,415.69 373.89,414.89 375.09,414.09"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="5.67" length="9.24" shape="371.70,405.03 370.64,407.59 370.85,409.42 372.33,410.52 375.09,410.89"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="12.70" length="22.40" shape="371.70,405.03 369.39,410.36 368.62,415.69 369.39,421.02 371.70,426.35"/>
        <lane id=":B4_11_1" index="1" speed="13.59" length="25.76" shape="368.93,403.43 366.27,409.56 365.39,415.69 366.27,421.82 368.93,427.95"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="12.74" length="3.89" shape="368.93,403.43 366.77,406.67"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="3.65" length="1.32" shape="368.93,403.43 367.74,404.01"/>
    </edge>
    <edge id=":B4_24" function="internal">
        <lane id=":B4_24_0" index="0" speed="12.74" length="18.66" shape="366.77,406.67 364.89,409.49 360.77,413.82 356.58,416.42 352.30,417.29"/>
    </edge>
    <edge id=":B4_25" function="internal">
        <lane id=":B4_25_0" index="0" speed="3.65" length="3.35" shape="367.74,404.01 367.64,404.07 366.74,404.01 366.25,403.27 366.16,401.83"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="10.76" length="15.91" shape="352.30,410.89 354.84,410.22 357.54,408.22 360.38,404.89 363.39,400.23"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="13.89" length="22.78" shape="352.30,410.89 375.09,410.89"/>
        <lane id=":B4_16_1" index="1" speed="13.89" length="22.78" shape="352.30,414.09 375.09,414.09"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="12.74" length="3.61" shape="352.30,414.09 355.84,414.81"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="3.65" length="1.44" shape="352.30,414.09 353.50,414.89"/>
    </edge>
    <edge id=":B4_26" function="internal">
        <lane id=":B4_26_0" index="0" speed="12.74" length="18.95" shape="355.84,414.81 356.58,414.96 360.77,417.56 364.89,421.89 368.93,427.95"/>
    </edge>
    <edge id=":B4_27" function="internal">
        <lane id=":B4_27_0" index="0" speed="3.65" length="3.23" shape="353.50,414.89 353.90,415.69 353.50,416.49 352.30,417.29"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.67" length="9.24" shape="423.39,327.23 421.69,325.04 420.00,324.30 418.31,325.03 416.61,327.23"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="22.78" shape="423.39,327.23 412.00,307.51"/>
        <lane id=":B5_1_1" index="1" speed="13.89" length="22.78" shape="426.16,325.63 414.77,305.91"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="8.80" length="5.36" shape="426.16,325.63 424.11,320.68"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="3.65" length="1.44" shape="426.16,325.63 426.25,324.19"/>
    </edge>
    <edge id=":B5_20" function="internal">
        <lane id=":B5_20_0" index="0" speed="8.80" length="19.01" shape="424.11,320.68 423.37,318.87 423.92,314.04 427.83,311.14 435.09,310.17"/>
    </edge>
    <edge id=":B5_21" function="internal">
        <lane id=":B5_21_0" index="0" speed="3.65" length="3.23" shape="426.25,324.19 426.74,323.45 427.64,323.39 428.93,324.03"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="5.67" length="9.24" shape="435.09,316.57 432.33,316.94 430.85,318.04 430.64,319.87 431.70,322.43"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="12.70" length="22.40" shape="435.09,316.57 429.31,317.24 424.31,319.24 420.08,322.57 416.61,327.23"/>
        <lane id=":B5_6_1" index="1" speed="13.59" length="25.76" shape="435.09,313.37 428.45,314.14 422.69,316.44 417.83,320.27 413.84,325.63"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="12.74" length="3.89" shape="435.09,313.37 431.20,313.12"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="3.65" length="1.32" shape="435.09,313.37 433.98,312.64"/>
    </edge>
    <edge id=":B5_22" function="internal">
        <lane id=":B5_22_0" index="0" speed="12.74" length="18.66" shape="431.20,313.12 427.81,312.90 422.00,311.50 417.65,309.17 414.77,305.91"/>
    </edge>
    <edge id=":B5_23" function="internal">
        <lane id=":B5_23_0" index="0" speed="3.65" length="3.35" shape="433.98,312.64 433.89,312.57 433.49,311.77 433.89,310.97 435.09,310.17"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="10.76" length="15.91" shape="420.31,302.71 422.16,304.57 425.23,305.90 429.54,306.70 435.09,306.97"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="13.89" length="22.78" shape="420.31,302.71 431.70,322.43"/>
        <lane id=":B5_11_1" index="1" speed="13.89" length="22.78" shape="417.54,304.31 428.93,324.03"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="12.74" length="3.61" shape="417.54,304.31 418.69,307.73"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="3.65" length="1.44" shape="417.54,304.31 417.45,305.75"/>
    </edge>
    <edge id=":B5_24" function="internal">
        <lane id=":B5_24_0" index="0" speed="12.74" length="18.95" shape="418.69,307.73 418.92,308.44 418.77,313.37 417.08,319.10 413.84,325.63"/>
    </edge>
    <edge id=":B5_25" function="internal">
        <lane id=":B5_25_0" index="0" speed="3.65" length="3.23" shape="417.45,305.75 416.95,306.49 416.06,306.55 414.77,305.91"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="10.76" length="15.91" shape="408.30,322.43 410.84,317.50 412.30,313.37 412.69,310.04 412.00,307.51"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="13.89" length="32.48" shape="408.30,322.43 413.32,315.67 419.46,310.84 426.72,307.94 435.09,306.97"/>
        <lane id=":B5_16_1" index="1" speed="13.89" length="29.12" shape="411.07,324.03 415.57,317.97 421.08,313.64 427.58,311.04 435.09,310.17"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="8.80" length="8.98" shape="411.07,324.03 415.54,318.23 417.06,317.57"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" speed="3.65" length="1.44" shape="411.07,324.03 412.36,323.39"/>
    </edge>
    <edge id=":B5_26" function="internal">
        <lane id=":B5_26_0" index="0" speed="8.80" length="15.38" shape="417.06,317.57 420.00,316.30 424.46,318.24 428.93,324.03"/>
    </edge>
    <edge id=":B5_27" function="internal">
        <lane id=":B5_27_0" index="0" speed="3.65" length="3.23" shape="412.36,323.39 413.26,323.45 413.75,324.19 413.84,325.63"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="5.67" length="9.24" shape="543.39,327.23 541.69,325.03 540.00,324.30 538.31,325.04 536.61,327.23"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="12.70" length="22.40" shape="543.39,327.23 539.92,322.57 535.69,319.24 530.69,317.24 524.91,316.57"/>
        <lane id=":B6_1_1" index="1" speed="13.59" length="25.76" shape="546.16,325.63 542.17,320.27 537.31,316.44 531.55,314.14 524.91,313.37"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="12.74" length="3.89" shape="546.16,325.63 544.43,322.14"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="3.65" length="1.32" shape="546.16,325.63 546.24,324.31"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" speed="12.74" length="18.66" shape="544.43,322.14 542.92,319.10 541.23,313.37 541.08,308.44 542.46,304.31"/>
    </edge>
    <edge id=":B6_20" function="internal">
        <lane id=":B6_20_0" index="0" speed="3.65" length="3.35" shape="546.24,324.31 546.25,324.19 546.74,323.45 547.64,323.39 548.93,324.03"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="10.76" length="15.91" shape="548.00,307.51 547.31,310.04 547.70,313.37 549.16,317.50 551.70,322.43"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="13.89" length="22.78" shape="548.00,307.51 536.61,327.23"/>
        <lane id=":B6_6_1" index="1" speed="13.89" length="22.78" shape="545.23,305.91 533.84,325.63"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="12.74" length="3.61" shape="545.23,305.91 542.84,308.61"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="3.65" length="1.44" shape="545.23,305.91 543.94,306.55"/>
    </edge>
    <edge id=":B6_21" function="internal">
        <lane id=":B6_21_0" index="0" speed="12.74" length="18.95" shape="542.84,308.61 542.35,309.17 538.00,311.50 532.19,312.90 524.91,313.37"/>
    </edge>
    <edge id=":B6_22" function="internal">
        <lane id=":B6_22_0" index="0" speed="3.65" length="3.23" shape="543.94,306.55 543.05,306.49 542.55,305.75 542.46,304.31"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="10.76" length="15.91" shape="524.91,306.97 530.46,306.70 534.77,305.90 537.84,304.57 539.69,302.71"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="13.89" length="29.12" shape="524.91,310.17 532.42,311.04 538.92,313.64 544.43,317.97 548.93,324.03"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="8.80" length="8.98" shape="524.91,310.17 532.17,311.14 533.51,312.13"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="3.65" length="1.44" shape="524.91,310.17 526.11,310.97"/>
    </edge>
    <edge id=":B6_23" function="internal">
        <lane id=":B6_23_0" index="0" speed="8.80" length="15.38" shape="533.51,312.13 536.08,314.04 536.63,318.87 533.84,325.63"/>
    </edge>
    <edge id=":B6_24" function="internal">
        <lane id=":B6_24_0" index="0" speed="3.65" length="3.23" shape="526.11,310.97 526.51,311.77 526.11,312.57 524.91,313.37"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" speed="5.67" length="9.24" shape="528.30,322.43 529.36,319.87 529.15,318.04 527.67,316.94 524.91,316.57"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="13.89" length="22.78" shape="528.30,322.43 539.69,302.71"/>
        <lane id=":B6_15_1" index="1" speed="13.89" length="22.78" shape="531.07,324.03 542.46,304.31"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" speed="8.80" length="5.36" shape="531.07,324.03 534.34,319.79"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" speed="3.65" length="1.44" shape="531.07,324.03 532.36,323.39"/>
    </edge>
    <edge id=":B6_25" function="internal">
        <lane id=":B6_25_0" index="0" speed="8.80" length="19.01" shape="534.34,319.79 535.54,318.24 540.00,316.30 544.46,318.23 548.93,324.03"/>
    </edge>
    <edge id=":B6_26" function="internal">
        <lane id=":B6_26_0" index="0" speed="3.65" length="3.23" shape="532.36,323.39 533.26,323.45 533.75,324.19 533.84,325.63"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="10.76" length="15.91" shape="727.70,420.49 725.16,421.16 722.46,423.16 719.62,426.49 716.61,431.15"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="22.78" shape="727.70,420.49 704.91,420.49"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="22.78" shape="727.70,417.29 704.91,417.29"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="12.74" length="3.61" shape="727.70,417.29 724.16,416.57"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" shape="727.70,417.29 726.50,416.49"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="12.74" length="18.95" shape="724.16,416.57 723.42,416.42 719.23,413.82 715.11,409.49 711.07,403.43"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="3.65" length="3.23" shape="726.50,416.49 726.10,415.69 726.50,414.89 727.70,414.09"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="10.76" length="15.91" shape="716.61,400.23 719.62,404.89 722.46,408.22 725.16,410.22 727.70,410.89"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="29.12" shape="713.84,401.83 716.84,408.76 717.85,415.69 716.84,422.62 713.84,429.55"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="8.80" length="8.98" shape="713.84,401.83 716.63,408.59 716.44,410.25"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="3.65" length="1.44" shape="713.84,401.83 713.75,403.27"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="8.80" length="15.38" shape="716.44,410.25 716.08,413.42 712.17,416.32 704.91,417.29"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="3.65" length="3.23" shape="713.75,403.27 713.26,404.01 712.36,404.07 711.07,403.43"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="5.67" length="9.24" shape="704.91,410.89 707.67,410.52 709.15,409.42 709.36,407.59 708.30,405.03"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="22.78" shape="704.91,410.89 727.70,410.89"/>
        <lane id=":C1_10_1" index="1" speed="13.89" length="22.78" shape="704.91,414.09 727.70,414.09"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.80" length="5.36" shape="704.91,414.09 710.23,414.80"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="3.65" length="1.44" shape="704.91,414.09 706.11,414.89"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="8.80" length="19.01" shape="710.23,414.80 712.17,415.06 716.08,417.96 716.63,422.79 713.84,429.55"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="3.65" length="3.23" shape="706.11,414.89 706.51,415.69 706.11,416.49 704.91,417.29"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="5.67" length="9.24" shape="708.30,426.35 709.36,423.79 709.15,421.96 707.67,420.86 704.91,420.49"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="12.70" length="22.40" shape="708.30,426.35 710.61,421.02 711.38,415.69 710.61,410.36 708.30,405.03"/>
        <lane id=":C1_15_1" index="1" speed="13.59" length="25.76" shape="711.07,427.95 713.73,421.82 714.61,415.69 713.73,409.56 711.07,403.43"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="12.74" length="3.89" shape="711.07,427.95 713.23,424.71"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="3.65" length="1.32" shape="711.07,427.95 712.26,427.37"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="12.74" length="18.66" shape="713.23,424.71 715.11,421.89 719.23,417.56 723.42,414.96 727.70,414.09"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="3.65" length="3.35" shape="712.26,427.37 712.36,427.31 713.26,427.37 713.75,428.11 713.84,429.55"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="10.76" length="15.91" shape="599.69,632.60 597.84,630.74 594.77,629.41 590.46,628.61 584.91,628.34"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="22.78" shape="599.69,632.60 588.30,612.88"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="22.78" shape="602.46,631.00 591.07,611.28"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="12.74" length="3.61" shape="602.46,631.00 601.31,627.58"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" shape="602.46,631.00 602.55,629.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="12.74" length="18.95" shape="601.31,627.58 601.08,626.87 601.23,621.94 602.92,616.21 606.16,609.68"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="3.23" shape="602.55,629.56 603.05,628.82 603.94,628.76 605.23,629.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="10.76" length="15.91" shape="611.70,612.88 609.16,617.81 607.70,621.94 607.31,625.27 608.00,627.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="29.12" shape="608.93,611.28 604.43,617.34 598.92,621.67 592.42,624.27 584.91,625.14"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="8.80" length="12.18" shape="608.93,611.28 604.46,617.07 600.00,619.01"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="3.65" length="1.44" shape="608.93,611.28 607.64,611.92"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="8.80" length="12.18" shape="600.00,619.01 595.54,617.07 591.07,611.28"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="607.64,611.92 606.74,611.86 606.25,611.12 606.16,609.68"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="5.67" length="9.24" shape="596.61,608.08 598.31,610.27 600.00,611.01 601.69,610.27 603.39,608.08"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="22.78" shape="596.61,608.08 608.00,627.80"/>
        <lane id=":C2_10_1" index="1" speed="13.89" length="22.78" shape="593.84,609.68 605.23,629.40"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.80" length="5.36" shape="593.84,609.68 595.89,614.63"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="3.65" length="1.44" shape="593.84,609.68 593.75,611.12"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="8.80" length="19.01" shape="595.89,614.63 596.63,616.44 596.08,621.27 592.17,624.17 584.91,625.14"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="593.75,611.12 593.26,611.86 592.36,611.92 591.07,611.28"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="5.67" length="9.24" shape="584.91,618.74 587.67,618.37 589.15,617.27 589.36,615.44 588.30,612.88"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="13.18" length="24.16" shape="584.91,618.74 592.25,618.17 598.23,616.47 602.87,613.64 606.16,609.68"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="12.74" length="3.89" shape="584.91,621.94 588.80,622.19"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="3.65" length="1.32" shape="584.91,621.94 586.02,622.67"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="12.74" length="18.66" shape="588.80,622.19 592.19,622.41 598.00,623.81 602.35,626.14 605.23,629.40"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" speed="3.65" length="3.35" shape="586.02,622.67 586.11,622.74 586.51,623.54 586.11,624.34 584.91,625.14"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.76" length="15.91" shape="375.09,628.34 369.54,628.61 365.23,629.41 362.16,630.74 360.31,632.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="29.12" shape="375.09,625.14 367.58,624.27 361.08,621.67 355.57,617.34 351.07,611.28"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.80" length="8.98" shape="375.09,625.14 367.83,624.17 366.49,623.18"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.65" length="1.44" shape="375.09,625.14 373.89,624.34"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="8.80" length="15.38" shape="366.49,623.18 363.92,621.27 363.37,616.44 366.16,609.68"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="3.65" length="3.23" shape="373.89,624.34 373.49,623.54 373.89,622.74 375.09,621.94"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.67" length="9.24" shape="371.70,612.88 370.64,615.44 370.85,617.27 372.33,618.37 375.09,618.74"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="22.78" shape="371.70,612.88 360.31,632.60"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="22.78" shape="368.93,611.28 357.54,631.00"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="8.80" length="5.36" shape="368.93,611.28 365.66,615.52"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="3.65" length="1.44" shape="368.93,611.28 367.64,611.92"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="8.80" length="19.01" shape="365.66,615.52 364.46,617.07 360.00,619.01 355.54,617.07 351.07,611.28"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="3.65" length="3.23" shape="367.64,611.92 366.74,611.86 366.25,611.12 366.16,609.68"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="5.67" length="9.24" shape="356.61,608.08 358.31,610.27 360.00,611.01 361.69,610.27 363.39,608.08"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.70" length="22.40" shape="356.61,608.08 360.08,612.74 364.31,616.07 369.31,618.07 375.09,618.74"/>
        <lane id=":C3_10_1" index="1" speed="13.59" length="25.76" shape="353.84,609.68 357.83,615.04 362.69,618.87 368.45,621.17 375.09,621.94"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="12.74" length="3.89" shape="353.84,609.68 355.57,613.17"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="3.65" length="1.32" shape="353.84,609.68 353.76,611.00"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="12.74" length="18.66" shape="355.57,613.17 357.08,616.21 358.77,621.94 358.92,626.87 357.54,631.00"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="3.65" length="3.35" shape="353.76,611.00 353.75,611.12 353.26,611.86 352.36,611.92 351.07,611.28"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="10.76" length="15.91" shape="352.00,627.80 352.69,625.27 352.30,621.94 350.84,617.81 348.30,612.88"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="13.89" length="22.78" shape="352.00,627.80 363.39,608.08"/>
        <lane id=":C3_15_1" index="1" speed="13.89" length="22.78" shape="354.77,629.40 366.16,609.68"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="12.74" length="3.61" shape="354.77,629.40 357.16,626.70"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="3.65" length="1.44" shape="354.77,629.40 356.06,628.76"/>
    </edge>
    <edge id=":C3_25" function="internal">
        <lane id=":C3_25_0" index="0" speed="12.74" length="18.95" shape="357.16,626.70 357.65,626.14 362.00,623.81 367.81,622.41 375.09,621.94"/>
    </edge>
    <edge id=":C3_26" function="internal">
        <lane id=":C3_26_0" index="0" speed="3.65" length="3.23" shape="356.06,628.76 356.95,628.82 357.45,629.56 357.54,631.00"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="10.76" length="15.91" shape="243.39,431.15 240.38,426.49 237.54,423.16 234.84,421.16 232.30,420.49"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="29.12" shape="246.16,429.55 243.16,422.62 242.15,415.69 243.16,408.76 246.16,401.83"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.80" length="8.98" shape="246.16,429.55 243.37,422.79 243.56,421.13"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="3.65" length="1.44" shape="246.16,429.55 246.25,428.11"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="8.80" length="15.38" shape="243.56,421.13 243.92,417.96 247.83,415.06 255.09,414.09"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" speed="3.65" length="3.23" shape="246.25,428.11 246.74,427.37 247.64,427.31 248.93,427.95"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.67" length="9.24" shape="255.09,420.49 252.33,420.86 250.85,421.96 250.64,423.79 251.70,426.35"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="22.78" shape="255.09,420.49 232.30,420.49"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="22.78" shape="255.09,417.29 232.30,417.29"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="8.80" length="5.36" shape="255.09,417.29 249.77,416.58"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="3.65" length="1.44" shape="255.09,417.29 253.89,416.49"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" speed="8.80" length="19.01" shape="249.77,416.58 247.83,416.32 243.92,413.42 243.37,408.59 246.16,401.83"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" speed="3.65" length="3.23" shape="253.89,416.49 253.49,415.69 253.89,414.89 255.09,414.09"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="5.67" length="9.24" shape="251.70,405.03 250.64,407.59 250.85,409.42 252.33,410.52 255.09,410.89"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="12.70" length="22.40" shape="251.70,405.03 249.39,410.36 248.62,415.69 249.39,421.02 251.70,426.35"/>
        <lane id=":C4_10_1" index="1" speed="13.59" length="25.76" shape="248.93,403.43 246.27,409.56 245.39,415.69 246.27,421.82 248.93,427.95"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="12.74" length="3.89" shape="248.93,403.43 246.77,406.67"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="3.65" length="1.32" shape="248.93,403.43 247.74,404.01"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" speed="12.74" length="18.66" shape="246.77,406.67 244.89,409.49 240.77,413.82 236.58,416.42 232.30,417.29"/>
    </edge>
    <edge id=":C4_24" function="internal">
        <lane id=":C4_24_0" index="0" speed="3.65" length="3.35" shape="247.74,404.01 247.64,404.07 246.74,404.01 246.25,403.27 246.16,401.83"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="10.76" length="15.91" shape="232.30,410.89 234.84,410.22 237.54,408.22 240.38,404.89 243.39,400.23"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="13.89" length="22.78" shape="232.30,410.89 255.09,410.89"/>
        <lane id=":C4_15_1" index="1" speed="13.89" length="22.78" shape="232.30,414.09 255.09,414.09"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="12.74" length="3.61" shape="232.30,414.09 235.84,414.81"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="3.65" length="1.44" shape="232.30,414.09 233.50,414.89"/>
    </edge>
    <edge id=":C4_25" function="internal">
        <lane id=":C4_25_0" index="0" speed="12.74" length="18.95" shape="235.84,414.81 236.58,414.96 240.77,417.56 244.89,421.89 248.93,427.95"/>
    </edge>
    <edge id=":C4_26" function="internal">
        <lane id=":C4_26_0" index="0" speed="3.65" length="3.23" shape="233.50,414.89 233.90,415.69 233.50,416.49 232.30,417.29"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.67" length="9.24" shape="363.39,223.31 361.69,221.12 360.00,220.38 358.31,221.11 356.61,223.31"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="22.78" shape="363.39,223.31 352.00,203.59"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="22.78" shape="366.16,221.71 354.77,201.99"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="8.80" length="5.36" shape="366.16,221.71 364.11,216.76"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="3.65" length="1.44" shape="366.16,221.71 366.25,220.27"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="8.80" length="19.01" shape="364.11,216.76 363.37,214.95 363.92,210.12 367.83,207.22 375.09,206.25"/>
    </edge>
    <edge id=":C5_20" function="internal">
        <lane id=":C5_20_0" index="0" speed="3.65" length="3.23" shape="366.25,220.27 366.74,219.53 367.64,219.47 368.93,220.11"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="5.67" length="9.24" shape="375.09,212.65 372.33,213.02 370.85,214.12 370.64,215.95 371.70,218.51"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="12.70" length="22.40" shape="375.09,212.65 369.31,213.32 364.31,215.32 360.08,218.65 356.61,223.31"/>
        <lane id=":C5_6_1" index="1" speed="13.59" length="25.76" shape="375.09,209.45 368.45,210.22 362.69,212.52 357.83,216.35 353.84,221.71"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="12.74" length="3.89" shape="375.09,209.45 371.20,209.20"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="3.65" length="1.32" shape="375.09,209.45 373.98,208.72"/>
    </edge>
    <edge id=":C5_21" function="internal">
        <lane id=":C5_21_0" index="0" speed="12.74" length="18.66" shape="371.20,209.20 367.81,208.98 362.00,207.58 357.65,205.25 354.77,201.99"/>
    </edge>
    <edge id=":C5_22" function="internal">
        <lane id=":C5_22_0" index="0" speed="3.65" length="3.35" shape="373.98,208.72 373.89,208.65 373.49,207.85 373.89,207.05 375.09,206.25"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="10.76" length="15.91" shape="360.31,198.79 362.16,200.65 365.23,201.98 369.54,202.78 375.09,203.05"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="13.89" length="22.78" shape="360.31,198.79 371.70,218.51"/>
        <lane id=":C5_11_1" index="1" speed="13.89" length="22.78" shape="357.54,200.39 368.93,220.11"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="12.74" length="3.61" shape="357.54,200.39 358.69,203.81"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="3.65" length="1.44" shape="357.54,200.39 357.45,201.82"/>
    </edge>
    <edge id=":C5_23" function="internal">
        <lane id=":C5_23_0" index="0" speed="12.74" length="18.95" shape="358.69,203.81 358.92,204.52 358.77,209.45 357.08,215.18 353.84,221.71"/>
    </edge>
    <edge id=":C5_24" function="internal">
        <lane id=":C5_24_0" index="0" speed="3.65" length="3.23" shape="357.45,201.82 356.95,202.57 356.06,202.62 354.77,201.99"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="10.76" length="15.91" shape="348.30,218.51 350.84,213.58 352.30,209.45 352.69,206.12 352.00,203.59"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="13.89" length="29.12" shape="351.07,220.11 355.57,214.05 361.08,209.72 367.58,207.12 375.09,206.25"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="8.80" length="8.98" shape="351.07,220.11 355.54,214.31 357.06,213.65"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="3.65" length="1.44" shape="351.07,220.11 352.36,219.47"/>
    </edge>
    <edge id=":C5_25" function="internal">
        <lane id=":C5_25_0" index="0" speed="8.80" length="15.38" shape="357.06,213.65 360.00,212.38 364.46,214.32 368.93,220.11"/>
    </edge>
    <edge id=":C5_26" function="internal">
        <lane id=":C5_26_0" index="0" speed="3.65" length="3.23" shape="352.36,219.47 353.26,219.53 353.75,220.27 353.84,221.71"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.67" length="9.24" shape="603.39,223.31 601.69,221.11 600.00,220.38 598.31,221.12 596.61,223.31"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="12.70" length="22.40" shape="603.39,223.31 599.92,218.65 595.69,215.32 590.69,213.32 584.91,212.65"/>
        <lane id=":C6_1_1" index="1" speed="13.59" length="25.76" shape="606.16,221.71 602.17,216.35 597.31,212.52 591.55,210.22 584.91,209.45"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="12.74" length="3.89" shape="606.16,221.71 604.43,218.22"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="3.65" length="1.32" shape="606.16,221.71 606.24,220.39"/>
    </edge>
    <edge id=":C6_20" function="internal">
        <lane id=":C6_20_0" index="0" speed="12.74" length="18.66" shape="604.43,218.22 602.92,215.18 601.23,209.45 601.08,204.52 602.46,200.39"/>
    </edge>
    <edge id=":C6_21" function="internal">
        <lane id=":C6_21_0" index="0" speed="3.65" length="3.35" shape="606.24,220.39 606.25,220.27 606.74,219.53 607.64,219.47 608.93,220.11"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="10.76" length="15.91" shape="608.00,203.59 607.31,206.12 607.70,209.45 609.16,213.58 611.70,218.51"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="13.89" length="22.78" shape="608.00,203.59 596.61,223.31"/>
        <lane id=":C6_6_1" index="1" speed="13.89" length="22.78" shape="605.23,201.99 593.84,221.71"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="12.74" length="3.61" shape="605.23,201.99 602.84,204.69"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="3.65" length="1.44" shape="605.23,201.99 603.94,202.62"/>
    </edge>
    <edge id=":C6_22" function="internal">
        <lane id=":C6_22_0" index="0" speed="12.74" length="18.95" shape="602.84,204.69 602.35,205.25 598.00,207.58 592.19,208.98 584.91,209.45"/>
    </edge>
    <edge id=":C6_23" function="internal">
        <lane id=":C6_23_0" index="0" speed="3.65" length="3.23" shape="603.94,202.62 603.05,202.57 602.55,201.82 602.46,200.39"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="10.76" length="15.91" shape="584.91,203.05 590.46,202.78 594.77,201.98 597.84,200.65 599.69,198.79"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="13.89" length="32.48" shape="584.91,203.05 593.28,204.02 600.54,206.92 606.68,211.75 611.70,218.51"/>
        <lane id=":C6_11_1" index="1" speed="13.89" length="29.12" shape="584.91,206.25 592.42,207.12 598.92,209.72 604.43,214.05 608.93,220.11"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="8.80" length="8.98" shape="584.91,206.25 592.17,207.22 593.51,208.21"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="3.65" length="1.44" shape="584.91,206.25 586.11,207.05"/>
    </edge>
    <edge id=":C6_24" function="internal">
        <lane id=":C6_24_0" index="0" speed="8.80" length="15.38" shape="593.51,208.21 596.08,210.12 596.63,214.95 593.84,221.71"/>
    </edge>
    <edge id=":C6_25" function="internal">
        <lane id=":C6_25_0" index="0" speed="3.65" length="3.23" shape="586.11,207.05 586.51,207.85 586.11,208.65 584.91,209.45"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="5.67" length="9.24" shape="588.30,218.51 589.36,215.95 589.15,214.12 587.67,213.02 584.91,212.65"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="13.89" length="22.78" shape="588.30,218.51 599.69,198.79"/>
        <lane id=":C6_16_1" index="1" speed="13.89" length="22.78" shape="591.07,220.11 602.46,200.39"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="8.80" length="5.36" shape="591.07,220.11 594.34,215.87"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="3.65" length="1.44" shape="591.07,220.11 592.36,219.47"/>
    </edge>
    <edge id=":C6_26" function="internal">
        <lane id=":C6_26_0" index="0" speed="8.80" length="19.01" shape="594.34,215.87 595.54,214.32 600.00,212.38 604.46,214.31 608.93,220.11"/>
    </edge>
    <edge id=":C6_27" function="internal">
        <lane id=":C6_27_0" index="0" speed="3.65" length="3.23" shape="592.36,219.47 593.26,219.53 593.75,220.27 593.84,221.71"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="10.76" length="15.91" shape="847.70,420.49 845.16,421.16 842.46,423.16 839.62,426.49 836.61,431.15"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="22.78" shape="847.70,420.49 824.91,420.49"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="22.78" shape="847.70,417.29 824.91,417.29"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="12.74" length="3.61" shape="847.70,417.29 844.16,416.57"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="3.65" length="1.44" shape="847.70,417.29 846.50,416.49"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="12.74" length="18.95" shape="844.16,416.57 843.42,416.42 839.23,413.82 835.11,409.49 831.07,403.43"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="3.65" length="3.23" shape="846.50,416.49 846.10,415.69 846.50,414.89 847.70,414.09"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="10.76" length="15.91" shape="836.61,400.23 839.62,404.89 842.46,408.22 845.16,410.22 847.70,410.89"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="13.89" length="29.12" shape="833.84,401.83 836.84,408.76 837.85,415.69 836.84,422.62 833.84,429.55"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="8.80" length="8.98" shape="833.84,401.83 836.63,408.59 836.44,410.25"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="3.65" length="1.44" shape="833.84,401.83 833.75,403.27"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="8.80" length="15.38" shape="836.44,410.25 836.08,413.42 832.17,416.32 824.91,417.29"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="3.65" length="3.23" shape="833.75,403.27 833.26,404.01 832.36,404.07 831.07,403.43"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="5.67" length="9.24" shape="824.91,410.89 827.67,410.52 829.15,409.42 829.36,407.59 828.30,405.03"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="22.78" shape="824.91,410.89 847.70,410.89"/>
        <lane id=":D1_10_1" index="1" speed="13.89" length="22.78" shape="824.91,414.09 847.70,414.09"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.80" length="5.36" shape="824.91,414.09 830.23,414.80"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="3.65" length="1.44" shape="824.91,414.09 826.11,414.89"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="8.80" length="19.01" shape="830.23,414.80 832.17,415.06 836.08,417.96 836.63,422.79 833.84,429.55"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="3.65" length="3.23" shape="826.11,414.89 826.51,415.69 826.11,416.49 824.91,417.29"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="5.67" length="9.24" shape="828.30,426.35 829.36,423.79 829.15,421.96 827.67,420.86 824.91,420.49"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="12.70" length="22.40" shape="828.30,426.35 830.61,421.02 831.38,415.69 830.61,410.36 828.30,405.03"/>
        <lane id=":D1_15_1" index="1" speed="13.59" length="25.76" shape="831.07,427.95 833.73,421.82 834.61,415.69 833.73,409.56 831.07,403.43"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="12.74" length="3.89" shape="831.07,427.95 833.23,424.71"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="3.65" length="1.32" shape="831.07,427.95 832.26,427.37"/>
    </edge>
    <edge id=":D1_25" function="internal">
        <lane id=":D1_25_0" index="0" speed="12.74" length="18.66" shape="833.23,424.71 835.11,421.89 839.23,417.56 843.42,414.96 847.70,414.09"/>
    </edge>
    <edge id=":D1_26" function="internal">
        <lane id=":D1_26_0" index="0" speed="3.65" length="3.35" shape="832.26,427.37 832.36,427.31 833.26,427.37 833.75,428.11 833.84,429.55"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="10.76" length="15.91" shape="659.69,736.52 657.84,734.66 654.77,733.33 650.46,732.53 644.91,732.26"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="22.78" shape="659.69,736.52 648.30,716.80"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="22.78" shape="662.46,734.92 651.07,715.20"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="12.74" length="3.61" shape="662.46,734.92 661.31,731.50"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="3.65" length="1.44" shape="662.46,734.92 662.55,733.48"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="12.74" length="18.95" shape="661.31,731.50 661.08,730.79 661.23,725.86 662.92,720.13 666.16,713.60"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="3.65" length="3.23" shape="662.55,733.48 663.05,732.74 663.94,732.68 665.23,733.32"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="10.76" length="15.91" shape="671.70,716.80 669.16,721.73 667.70,725.86 667.31,729.19 668.00,731.72"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="13.89" length="29.12" shape="668.93,715.20 664.43,721.26 658.92,725.59 652.42,728.19 644.91,729.06"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="8.80" length="8.98" shape="668.93,715.20 664.46,720.99 662.94,721.66"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="3.65" length="1.44" shape="668.93,715.20 667.64,715.84"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="8.80" length="15.38" shape="662.94,721.66 660.00,722.93 655.54,720.99 651.07,715.20"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="3.65" length="3.23" shape="667.64,715.84 666.74,715.78 666.25,715.04 666.16,713.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="5.67" length="9.24" shape="656.61,712.00 658.31,714.19 660.00,714.93 661.69,714.20 663.39,712.00"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="22.78" shape="656.61,712.00 668.00,731.72"/>
        <lane id=":D2_10_1" index="1" speed="13.89" length="22.78" shape="653.84,713.60 665.23,733.32"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.80" length="5.36" shape="653.84,713.60 655.89,718.55"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="3.65" length="1.44" shape="653.84,713.60 653.75,715.04"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="8.80" length="19.01" shape="655.89,718.55 656.63,720.36 656.08,725.19 652.17,728.09 644.91,729.06"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="3.65" length="3.23" shape="653.75,715.04 653.26,715.78 652.36,715.84 651.07,715.20"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="5.67" length="9.24" shape="644.91,722.66 647.67,722.29 649.15,721.19 649.36,719.36 648.30,716.80"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="12.70" length="22.40" shape="644.91,722.66 650.69,721.99 655.69,719.99 659.92,716.66 663.39,712.00"/>
        <lane id=":D2_15_1" index="1" speed="13.59" length="25.76" shape="644.91,725.86 651.55,725.09 657.31,722.79 662.17,718.96 666.16,713.60"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="12.74" length="3.89" shape="644.91,725.86 648.80,726.11"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="3.65" length="1.32" shape="644.91,725.86 646.02,726.59"/>
    </edge>
    <edge id=":D2_25" function="internal">
        <lane id=":D2_25_0" index="0" speed="12.74" length="18.66" shape="648.80,726.11 652.19,726.33 658.00,727.73 662.35,730.06 665.23,733.32"/>
    </edge>
    <edge id=":D2_26" function="internal">
        <lane id=":D2_26_0" index="0" speed="3.65" length="3.35" shape="646.02,726.59 646.11,726.66 646.51,727.46 646.11,728.26 644.91,729.06"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="10.76" length="15.91" shape="315.09,732.26 309.54,732.53 305.23,733.33 302.16,734.66 300.31,736.52"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="29.12" shape="315.09,729.06 307.58,728.19 301.08,725.59 295.57,721.26 291.07,715.20"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.80" length="8.98" shape="315.09,729.06 307.83,728.09 306.49,727.10"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="3.65" length="1.44" shape="315.09,729.06 313.89,728.26"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="8.80" length="15.38" shape="306.49,727.10 303.92,725.19 303.37,720.36 306.16,713.60"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="3.65" length="3.23" shape="313.89,728.26 313.49,727.46 313.89,726.66 315.09,725.86"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="5.67" length="9.24" shape="311.70,716.80 310.64,719.36 310.85,721.19 312.33,722.29 315.09,722.66"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="22.78" shape="311.70,716.80 300.31,736.52"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="22.78" shape="308.93,715.20 297.54,734.92"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="8.80" length="5.36" shape="308.93,715.20 305.66,719.44"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="3.65" length="1.44" shape="308.93,715.20 307.64,715.84"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="8.80" length="19.01" shape="305.66,719.44 304.46,720.99 300.00,722.93 295.54,720.99 291.07,715.20"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="3.65" length="3.23" shape="307.64,715.84 306.74,715.78 306.25,715.04 306.16,713.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="5.67" length="9.24" shape="296.61,712.00 298.31,714.20 300.00,714.93 301.69,714.19 303.39,712.00"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="12.70" length="22.40" shape="296.61,712.00 300.08,716.66 304.31,719.99 309.31,721.99 315.09,722.66"/>
        <lane id=":D3_10_1" index="1" speed="13.59" length="25.76" shape="293.84,713.60 297.83,718.96 302.69,722.79 308.45,725.09 315.09,725.86"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="12.74" length="3.89" shape="293.84,713.60 295.57,717.09"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="3.65" length="1.32" shape="293.84,713.60 293.76,714.92"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="12.74" length="18.66" shape="295.57,717.09 297.08,720.13 298.77,725.86 298.92,730.79 297.54,734.92"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="3.65" length="3.35" shape="293.76,714.92 293.75,715.04 293.26,715.78 292.36,715.84 291.07,715.20"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="10.76" length="15.91" shape="292.00,731.72 292.69,729.19 292.30,725.86 290.84,721.73 288.30,716.80"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="13.89" length="22.78" shape="292.00,731.72 303.39,712.00"/>
        <lane id=":D3_15_1" index="1" speed="13.89" length="22.78" shape="294.77,733.32 306.16,713.60"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="12.74" length="3.61" shape="294.77,733.32 297.16,730.62"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="3.65" length="1.44" shape="294.77,733.32 296.06,732.68"/>
    </edge>
    <edge id=":D3_25" function="internal">
        <lane id=":D3_25_0" index="0" speed="12.74" length="18.95" shape="297.16,730.62 297.65,730.06 302.00,727.73 307.81,726.33 315.09,725.86"/>
    </edge>
    <edge id=":D3_26" function="internal">
        <lane id=":D3_26_0" index="0" speed="3.65" length="3.23" shape="296.06,732.68 296.95,732.74 297.45,733.48 297.54,734.92"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="10.76" length="15.91" shape="123.39,431.15 120.38,426.49 117.54,423.16 114.84,421.16 112.30,420.49"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="29.12" shape="126.16,429.55 123.16,422.62 122.15,415.69 123.16,408.76 126.16,401.83"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.80" length="8.98" shape="126.16,429.55 123.37,422.79 123.56,421.13"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="3.65" length="1.44" shape="126.16,429.55 126.25,428.11"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="8.80" length="15.38" shape="123.56,421.13 123.92,417.96 127.83,415.06 135.09,414.09"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" speed="3.65" length="3.23" shape="126.25,428.11 126.74,427.37 127.64,427.31 128.93,427.95"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="5.67" length="9.24" shape="135.09,420.49 132.33,420.86 130.85,421.96 130.64,423.79 131.70,426.35"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="22.78" shape="135.09,420.49 112.30,420.49"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="22.78" shape="135.09,417.29 112.30,417.29"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="8.80" length="5.36" shape="135.09,417.29 129.77,416.58"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="3.65" length="1.44" shape="135.09,417.29 133.89,416.49"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" speed="8.80" length="19.01" shape="129.77,416.58 127.83,416.32 123.92,413.42 123.37,408.59 126.16,401.83"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" speed="3.65" length="3.23" shape="133.89,416.49 133.49,415.69 133.89,414.89 135.09,414.09"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="5.67" length="9.24" shape="131.70,405.03 130.64,407.59 130.85,409.42 132.33,410.52 135.09,410.89"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="12.70" length="22.40" shape="131.70,405.03 129.39,410.36 128.62,415.69 129.39,421.02 131.70,426.35"/>
        <lane id=":D4_10_1" index="1" speed="13.59" length="25.76" shape="128.93,403.43 126.27,409.56 125.39,415.69 126.27,421.82 128.93,427.95"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="12.74" length="3.89" shape="128.93,403.43 126.77,406.67"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="3.65" length="1.32" shape="128.93,403.43 127.74,404.01"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" speed="12.74" length="18.66" shape="126.77,406.67 124.89,409.49 120.77,413.82 116.58,416.42 112.30,417.29"/>
    </edge>
    <edge id=":D4_24" function="internal">
        <lane id=":D4_24_0" index="0" speed="3.65" length="3.35" shape="127.74,404.01 127.64,404.07 126.74,404.01 126.25,403.27 126.16,401.83"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="10.76" length="15.91" shape="112.30,410.89 114.84,410.22 117.54,408.22 120.38,404.89 123.39,400.23"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="13.89" length="22.78" shape="112.30,410.89 135.09,410.89"/>
        <lane id=":D4_15_1" index="1" speed="13.89" length="22.78" shape="112.30,414.09 135.09,414.09"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="12.74" length="3.61" shape="112.30,414.09 115.84,414.81"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="3.65" length="1.44" shape="112.30,414.09 113.50,414.89"/>
    </edge>
    <edge id=":D4_25" function="internal">
        <lane id=":D4_25_0" index="0" speed="12.74" length="18.95" shape="115.84,414.81 116.58,414.96 120.77,417.56 124.89,421.89 128.93,427.95"/>
    </edge>
    <edge id=":D4_26" function="internal">
        <lane id=":D4_26_0" index="0" speed="3.65" length="3.23" shape="113.50,414.89 113.90,415.69 113.50,416.49 112.30,417.29"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.67" length="9.24" shape="303.39,119.38 301.69,117.19 300.00,116.45 298.31,117.19 296.61,119.38"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="22.78" shape="303.39,119.38 292.00,99.66"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="22.78" shape="306.16,117.78 294.77,98.06"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="8.81" length="5.36" shape="306.16,117.78 304.11,112.83"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="3.65" length="1.44" shape="306.16,117.78 306.25,116.35"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" speed="8.81" length="19.01" shape="304.11,112.83 303.37,111.02 303.92,106.19 307.83,103.29 315.08,102.32"/>
    </edge>
    <edge id=":D5_20" function="internal">
        <lane id=":D5_20_0" index="0" speed="3.65" length="3.23" shape="306.25,116.35 306.74,115.60 307.64,115.55 308.93,116.18"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="5.67" length="9.24" shape="315.08,108.72 312.33,109.09 310.85,110.19 310.64,112.02 311.70,114.58"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="12.70" length="22.40" shape="315.08,108.72 309.31,109.39 304.31,111.39 300.08,114.72 296.61,119.38"/>
        <lane id=":D5_6_1" index="1" speed="13.59" length="25.76" shape="315.08,105.52 308.45,106.29 302.69,108.59 297.83,112.42 293.84,117.78"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="12.74" length="3.89" shape="315.08,105.52 311.20,105.27"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="3.65" length="1.32" shape="315.08,105.52 313.98,104.79"/>
    </edge>
    <edge id=":D5_21" function="internal">
        <lane id=":D5_21_0" index="0" speed="12.74" length="18.66" shape="311.20,105.27 307.81,105.05 302.00,103.65 297.65,101.32 294.77,98.06"/>
    </edge>
    <edge id=":D5_22" function="internal">
        <lane id=":D5_22_0" index="0" speed="3.65" length="3.35" shape="313.98,104.79 313.88,104.72 313.48,103.92 313.88,103.12 315.08,102.32"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="10.76" length="15.91" shape="300.31,94.86 302.16,96.72 305.23,98.05 309.54,98.85 315.08,99.12"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="13.89" length="22.78" shape="300.31,94.86 311.70,114.58"/>
        <lane id=":D5_11_1" index="1" speed="13.89" length="22.78" shape="297.54,96.46 308.93,116.18"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="12.74" length="3.61" shape="297.54,96.46 298.69,99.88"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="3.65" length="1.44" shape="297.54,96.46 297.45,97.90"/>
    </edge>
    <edge id=":D5_23" function="internal">
        <lane id=":D5_23_0" index="0" speed="12.74" length="18.95" shape="298.69,99.88 298.92,100.59 298.77,105.52 297.08,111.25 293.84,117.78"/>
    </edge>
    <edge id=":D5_24" function="internal">
        <lane id=":D5_24_0" index="0" speed="3.65" length="3.23" shape="297.45,97.90 296.95,98.64 296.06,98.70 294.77,98.06"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="10.76" length="15.91" shape="288.30,114.58 290.84,109.65 292.30,105.52 292.69,102.19 292.00,99.66"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="13.89" length="29.12" shape="291.07,116.18 295.57,110.12 301.08,105.79 307.58,103.19 315.08,102.32"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" speed="8.80" length="8.98" shape="291.07,116.18 295.54,110.39 297.06,109.72"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="3.65" length="1.44" shape="291.07,116.18 292.36,115.55"/>
    </edge>
    <edge id=":D5_25" function="internal">
        <lane id=":D5_25_0" index="0" speed="8.80" length="15.38" shape="297.06,109.72 300.00,108.45 304.46,110.39 308.93,116.18"/>
    </edge>
    <edge id=":D5_26" function="internal">
        <lane id=":D5_26_0" index="0" speed="3.65" length="3.23" shape="292.36,115.55 293.26,115.60 293.75,116.35 293.84,117.78"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="5.67" length="9.24" shape="663.39,119.38 661.69,117.19 660.00,116.45 658.31,117.19 656.61,119.38"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="12.70" length="22.40" shape="663.39,119.38 659.92,114.72 655.69,111.39 650.69,109.39 644.92,108.72"/>
        <lane id=":D6_1_1" index="1" speed="13.59" length="25.76" shape="666.16,117.78 662.17,112.42 657.31,108.59 651.55,106.29 644.92,105.52"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="12.74" length="3.89" shape="666.16,117.78 664.43,114.29"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="3.65" length="1.32" shape="666.16,117.78 666.24,116.46"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" speed="12.74" length="18.66" shape="664.43,114.29 662.92,111.25 661.23,105.52 661.08,100.59 662.46,96.46"/>
    </edge>
    <edge id=":D6_20" function="internal">
        <lane id=":D6_20_0" index="0" speed="3.65" length="3.35" shape="666.24,116.46 666.25,116.35 666.74,115.60 667.64,115.55 668.93,116.18"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="10.76" length="15.91" shape="668.00,99.66 667.31,102.19 667.70,105.52 669.16,109.65 671.70,114.58"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="13.89" length="22.78" shape="668.00,99.66 656.61,119.38"/>
        <lane id=":D6_6_1" index="1" speed="13.89" length="22.78" shape="665.23,98.06 653.84,117.78"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="12.74" length="3.61" shape="665.23,98.06 662.84,100.76"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="3.65" length="1.44" shape="665.23,98.06 663.94,98.70"/>
    </edge>
    <edge id=":D6_21" function="internal">
        <lane id=":D6_21_0" index="0" speed="12.74" length="18.95" shape="662.84,100.76 662.35,101.32 658.00,103.65 652.19,105.05 644.92,105.52"/>
    </edge>
    <edge id=":D6_22" function="internal">
        <lane id=":D6_22_0" index="0" speed="3.65" length="3.23" shape="663.94,98.70 663.05,98.64 662.55,97.90 662.46,96.46"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="10.76" length="15.91" shape="644.92,99.12 650.46,98.85 654.77,98.05 657.84,96.72 659.69,94.86"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="13.89" length="29.12" shape="644.92,102.32 652.42,103.19 658.92,105.79 664.43,110.12 668.93,116.18"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="8.81" length="8.98" shape="644.92,102.32 652.17,103.29 653.51,104.28"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="3.65" length="1.44" shape="644.92,102.32 646.12,103.12"/>
    </edge>
    <edge id=":D6_23" function="internal">
        <lane id=":D6_23_0" index="0" speed="8.81" length="15.38" shape="653.51,104.28 656.08,106.19 656.63,111.02 653.84,117.78"/>
    </edge>
    <edge id=":D6_24" function="internal">
        <lane id=":D6_24_0" index="0" speed="3.65" length="3.23" shape="646.12,103.12 646.52,103.92 646.12,104.72 644.92,105.52"/>
    </edge>
    <edge id=":D6_14" function="internal">
        <lane id=":D6_14_0" index="0" speed="5.67" length="9.24" shape="648.30,114.58 649.36,112.02 649.15,110.19 647.67,109.09 644.92,108.72"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="13.89" length="22.78" shape="648.30,114.58 659.69,94.86"/>
        <lane id=":D6_15_1" index="1" speed="13.89" length="22.78" shape="651.07,116.18 662.46,96.46"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" speed="8.80" length="5.36" shape="651.07,116.18 654.34,111.94"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="3.65" length="1.44" shape="651.07,116.18 652.36,115.55"/>
    </edge>
    <edge id=":D6_25" function="internal">
        <lane id=":D6_25_0" index="0" speed="8.80" length="19.01" shape="654.34,111.94 655.54,110.39 660.00,108.45 664.46,110.39 668.93,116.18"/>
    </edge>
    <edge id=":D6_26" function="internal">
        <lane id=":D6_26_0" index="0" speed="3.65" length="3.23" shape="652.36,115.55 653.26,115.60 653.75,116.35 653.84,117.78"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="13.89" length="32.48" shape="956.61,400.23 959.96,407.96 961.08,415.69 959.96,423.42 956.61,431.15"/>
        <lane id=":E1_0_1" index="1" speed="13.89" length="29.12" shape="953.84,401.83 956.84,408.76 957.85,415.69 956.84,422.62 953.84,429.55"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.80" length="8.98" shape="953.84,401.83 956.63,408.59 956.44,410.25"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="3.65" length="1.44" shape="953.84,401.83 953.75,403.27"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="8.80" length="15.38" shape="956.44,410.25 956.08,413.42 952.17,416.32 944.91,417.29"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="3.65" length="3.23" shape="953.75,403.27 953.26,404.01 952.36,404.07 951.07,403.43"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="5.67" length="9.24" shape="944.91,410.89 947.67,410.52 949.15,409.42 949.36,407.59 948.30,405.03"/>
        <lane id=":E1_4_1" index="1" speed="7.40" length="16.80" shape="944.91,414.09 949.92,413.42 952.61,411.42 953.00,408.09 951.07,403.43"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="8.80" length="24.37" shape="944.91,414.09 952.17,415.06 956.08,417.96 956.63,422.79 953.84,429.55"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="3.65" length="2.34" shape="944.91,414.09 946.11,414.89 946.51,415.69"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="3.65" length="2.34" shape="946.51,415.69 946.11,416.49 944.91,417.29"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="5.67" length="9.24" shape="948.30,426.35 949.36,423.79 949.15,421.96 947.67,420.86 944.91,420.49"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="12.70" length="22.40" shape="948.30,426.35 950.61,421.02 951.38,415.69 950.61,410.36 948.30,405.03"/>
        <lane id=":E1_9_1" index="1" speed="13.59" length="25.76" shape="951.07,427.95 953.73,421.82 954.61,415.69 953.73,409.56 951.07,403.43"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="3.65" length="1.32" shape="951.07,427.95 952.26,427.37"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="3.65" length="3.35" shape="952.26,427.37 952.36,427.31 953.26,427.37 953.75,428.11 953.84,429.55"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="13.89" length="32.48" shape="731.70,820.72 726.68,827.48 720.54,832.31 713.28,835.21 704.91,836.18"/>
        <lane id=":E2_0_1" index="1" speed="13.89" length="29.12" shape="728.93,819.12 724.43,825.18 718.92,829.51 712.42,832.11 704.91,832.98"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.80" length="8.98" shape="728.93,819.12 724.46,824.92 722.94,825.58"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="3.65" length="1.44" shape="728.93,819.12 727.64,819.76"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="8.80" length="15.38" shape="722.94,825.58 720.00,826.85 715.54,824.91 711.07,819.12"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="3.65" length="3.23" shape="727.64,819.76 726.74,819.70 726.25,818.96 726.16,817.52"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="5.67" length="9.24" shape="716.61,815.92 718.31,818.11 720.00,818.85 721.69,818.12 723.39,815.92"/>
        <lane id=":E2_4_1" index="1" speed="7.40" length="16.80" shape="713.84,817.52 716.92,821.51 720.00,822.85 723.08,821.52 726.16,817.52"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="8.80" length="24.37" shape="713.84,817.52 716.63,824.28 716.08,829.11 712.17,832.01 704.91,832.98"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="3.65" length="2.34" shape="713.84,817.52 713.75,818.96 713.26,819.70"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="3.65" length="2.34" shape="713.26,819.70 712.36,819.76 711.07,819.12"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="5.67" length="9.24" shape="704.91,826.58 707.67,826.21 709.15,825.11 709.36,823.28 708.30,820.72"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="12.70" length="22.40" shape="704.91,826.58 710.69,825.91 715.69,823.91 719.92,820.58 723.39,815.92"/>
        <lane id=":E2_9_1" index="1" speed="13.59" length="25.76" shape="704.91,829.78 711.55,829.01 717.31,826.71 722.17,822.88 726.16,817.52"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="3.65" length="1.32" shape="704.91,829.78 706.02,830.51"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="3.65" length="3.35" shape="706.02,830.51 706.11,830.58 706.51,831.38 706.11,832.18 704.91,832.98"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="13.89" length="32.48" shape="255.09,836.18 246.72,835.21 239.46,832.31 233.32,827.48 228.30,820.72"/>
        <lane id=":E3_0_1" index="1" speed="13.89" length="29.12" shape="255.09,832.98 247.58,832.11 241.08,829.51 235.57,825.18 231.07,819.12"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.80" length="8.98" shape="255.09,832.98 247.83,832.01 246.49,831.02"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="3.65" length="1.44" shape="255.09,832.98 253.89,832.18"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="8.80" length="15.38" shape="246.49,831.02 243.92,829.11 243.37,824.28 246.16,817.52"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="3.65" length="3.23" shape="253.89,832.18 253.49,831.38 253.89,830.58 255.09,829.78"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="5.67" length="9.24" shape="251.70,820.72 250.64,823.28 250.85,825.11 252.33,826.21 255.09,826.58"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.80" length="24.37" shape="248.93,819.12 244.46,824.91 240.00,826.85 235.54,824.92 231.07,819.12"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="3.65" length="2.34" shape="248.93,819.12 247.64,819.76 246.74,819.70"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="3.65" length="2.34" shape="246.74,819.70 246.25,818.96 246.16,817.52"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="5.67" length="9.24" shape="236.61,815.92 238.31,818.12 240.00,818.85 241.69,818.11 243.39,815.92"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="12.70" length="22.40" shape="236.61,815.92 240.08,820.58 244.31,823.91 249.31,825.91 255.09,826.58"/>
        <lane id=":E3_8_1" index="1" speed="13.59" length="25.76" shape="233.84,817.52 237.83,822.88 242.69,826.71 248.45,829.01 255.09,829.78"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="3.65" length="1.32" shape="233.84,817.52 233.76,818.84"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="3.65" length="3.35" shape="233.76,818.84 233.75,818.96 233.26,819.70 232.36,819.76 231.07,819.12"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="13.89" length="32.48" shape="3.39,431.15 0.04,423.42 -1.08,415.69 0.04,407.96 3.39,400.23"/>
        <lane id=":E4_0_1" index="1" speed="13.89" length="29.12" shape="6.16,429.55 3.16,422.62 2.15,415.69 3.16,408.76 6.16,401.83"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.80" length="8.98" shape="6.16,429.55 3.37,422.79 3.56,421.13"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="3.65" length="1.44" shape="6.16,429.55 6.25,428.11"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="8.80" length="15.38" shape="3.56,421.13 3.92,417.96 7.83,415.06 15.09,414.09"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="3.65" length="3.23" shape="6.25,428.11 6.74,427.37 7.64,427.31 8.93,427.95"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="5.67" length="9.24" shape="15.09,420.49 12.33,420.86 10.85,421.96 10.64,423.79 11.70,426.35"/>
        <lane id=":E4_4_1" index="1" speed="7.40" length="16.80" shape="15.09,417.29 10.08,417.96 7.39,419.96 7.00,423.29 8.93,427.95"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="8.80" length="24.37" shape="15.09,417.29 7.83,416.32 3.92,413.42 3.37,408.59 6.16,401.83"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="3.65" length="2.34" shape="15.09,417.29 13.89,416.49 13.49,415.69"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="3.65" length="2.34" shape="13.49,415.69 13.89,414.89 15.09,414.09"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="5.67" length="9.24" shape="11.70,405.03 10.64,407.59 10.85,409.42 12.33,410.52 15.09,410.89"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="12.70" length="22.40" shape="11.70,405.03 9.39,410.36 8.62,415.69 9.39,421.02 11.70,426.35"/>
        <lane id=":E4_9_1" index="1" speed="13.59" length="25.76" shape="8.93,403.43 6.27,409.56 5.39,415.69 6.27,421.82 8.93,427.95"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="3.65" length="1.32" shape="8.93,403.43 7.74,404.01"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="3.65" length="3.35" shape="7.74,404.01 7.64,404.07 6.74,404.01 6.25,403.27 6.16,401.83"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="5.67" length="9.24" shape="243.39,15.46 241.69,13.27 240.00,12.53 238.31,13.26 236.61,15.46"/>
        <lane id=":E5_0_1" index="1" speed="7.40" length="16.80" shape="246.16,13.86 243.08,9.87 240.00,8.53 236.92,9.86 233.84,13.86"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="8.80" length="24.37" shape="246.16,13.86 243.37,7.10 243.92,2.27 247.83,-0.63 255.09,-1.60"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="3.65" length="2.34" shape="246.16,13.86 246.25,12.42 246.74,11.68"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="3.65" length="2.34" shape="246.74,11.68 247.64,11.62 248.93,12.26"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="5.67" length="9.24" shape="255.09,4.80 252.33,5.17 250.85,6.27 250.64,8.10 251.70,10.66"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="12.70" length="22.40" shape="255.09,4.80 249.31,5.47 244.31,7.47 240.08,10.80 236.61,15.46"/>
        <lane id=":E5_5_1" index="1" speed="13.59" length="25.76" shape="255.09,1.60 248.45,2.37 242.69,4.67 237.83,8.50 233.84,13.86"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="3.65" length="1.32" shape="255.09,1.60 253.98,0.87"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="3.65" length="3.35" shape="253.98,0.87 253.89,0.80 253.49,0.00 253.89,-0.80 255.09,-1.60"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="13.89" length="32.48" shape="228.30,10.66 233.32,3.90 239.46,-0.93 246.72,-3.83 255.09,-4.80"/>
        <lane id=":E5_8_1" index="1" speed="13.89" length="29.12" shape="231.07,12.26 235.57,6.20 241.08,1.87 247.58,-0.73 255.09,-1.60"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="8.80" length="8.98" shape="231.07,12.26 235.54,6.46 237.06,5.80"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="3.65" length="1.44" shape="231.07,12.26 232.36,11.62"/>
    </edge>
    <edge id=":E5_14" function="internal">
        <lane id=":E5_14_0" index="0" speed="8.80" length="15.38" shape="237.06,5.80 240.00,4.53 244.46,6.47 248.93,12.26"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="3.65" length="3.23" shape="232.36,11.62 233.26,11.68 233.75,12.42 233.84,13.86"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="5.67" length="9.24" shape="723.39,15.46 721.69,13.26 720.00,12.53 718.31,13.27 716.61,15.46"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="12.70" length="22.40" shape="723.39,15.46 719.92,10.80 715.69,7.47 710.69,5.47 704.91,4.80"/>
        <lane id=":E6_1_1" index="1" speed="13.59" length="25.76" shape="726.16,13.86 722.17,8.50 717.31,4.67 711.55,2.37 704.91,1.60"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="3.65" length="1.32" shape="726.16,13.86 726.24,12.54"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="3.65" length="3.35" shape="726.24,12.54 726.25,12.42 726.74,11.68 727.64,11.62 728.93,12.26"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="13.89" length="32.48" shape="704.91,-4.80 713.28,-3.83 720.54,-0.93 726.68,3.90 731.70,10.66"/>
        <lane id=":E6_4_1" index="1" speed="13.89" length="29.12" shape="704.91,-1.60 712.42,-0.73 718.92,1.87 724.43,6.20 728.93,12.26"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="8.80" length="8.98" shape="704.91,-1.60 712.17,-0.63 713.51,0.36"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="3.65" length="1.44" shape="704.91,-1.60 706.11,-0.80"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="8.80" length="15.38" shape="713.51,0.36 716.08,2.27 716.63,7.10 713.84,13.86"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="3.65" length="3.23" shape="706.11,-0.80 706.51,0.00 706.11,0.80 704.91,1.60"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="5.67" length="9.24" shape="708.30,10.66 709.36,8.10 709.15,6.27 707.67,5.17 704.91,4.80"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="8.80" length="24.37" shape="711.07,12.26 715.54,6.47 720.00,4.53 724.46,6.46 728.93,12.26"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="3.65" length="2.34" shape="711.07,12.26 712.36,11.62 713.26,11.68"/>
    </edge>
    <edge id=":E6_14" function="internal">
        <lane id=":E6_14_0" index="0" speed="3.65" length="2.34" shape="713.26,11.68 713.75,12.42 713.84,13.86"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="89.83" shape="495.09,410.89 584.91,410.89"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="89.83" shape="495.09,414.09 584.91,414.09"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="89.83" shape="491.70,426.36 536.61,504.16"/>
        <lane id="A1B2_1" index="1" speed="13.89" length="89.83" shape="488.93,427.96 533.84,505.76"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="89.83" shape="476.61,431.15 431.70,508.95"/>
        <lane id="A1B3_1" index="1" speed="13.89" length="89.83" shape="473.84,429.55 428.93,507.35"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="89.83" shape="464.91,420.49 375.09,420.49"/>
        <lane id="A1B4_1" index="1" speed="13.89" length="89.83" shape="464.91,417.29 375.09,417.29"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.89" length="89.83" shape="468.30,405.03 423.39,327.23"/>
        <lane id="A1B5_1" index="1" speed="13.89" length="89.83" shape="471.07,403.43 426.16,325.63"/>
    </edge>
    <edge id="A1B6" from="A1" to="B6" priority="-1">
        <lane id="A1B6_0" index="0" speed="13.89" length="89.83" shape="483.39,400.23 528.30,322.43"/>
        <lane id="A1B6_1" index="1" speed="13.89" length="89.83" shape="486.16,401.83 531.07,324.03"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="89.83" shape="584.91,420.49 495.09,420.49"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="89.83" shape="584.91,417.29 495.09,417.29"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="89.84" shape="596.61,431.15 551.70,508.95"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="89.84" shape="593.84,429.55 548.93,507.35"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="13.89" length="89.83" shape="588.30,405.03 543.39,327.23"/>
        <lane id="B1B6_1" index="1" speed="13.89" length="89.83" shape="591.07,403.43 546.16,325.63"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="97.22" shape="607.70,410.89 704.91,410.89"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="97.22" shape="607.70,414.09 704.91,414.09"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="89.83" shape="528.30,508.95 483.39,431.15"/>
        <lane id="B2A1_1" index="1" speed="13.89" length="89.83" shape="531.07,507.35 486.16,429.55"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="89.84" shape="543.39,504.16 588.30,426.35"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="89.84" shape="546.16,505.76 591.07,427.95"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="89.83" shape="524.92,524.42 435.08,524.42"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="89.83" shape="524.92,521.22 435.08,521.22"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="97.22" shape="548.00,523.88 596.61,608.08"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="97.22" shape="545.23,525.48 593.84,609.68"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="89.83" shape="423.39,504.16 468.30,426.36"/>
        <lane id="B3A1_1" index="1" speed="13.89" length="89.83" shape="426.16,505.76 471.07,427.96"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="89.83" shape="435.08,514.82 524.92,514.82"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="89.83" shape="435.08,518.02 524.92,518.02"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="89.84" shape="408.30,508.95 363.39,431.15"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="89.84" shape="411.07,507.35 366.16,429.55"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="97.22" shape="420.31,528.68 371.70,612.88"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="97.22" shape="417.54,527.08 368.93,611.28"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="89.83" shape="375.09,410.89 464.91,410.89"/>
        <lane id="B4A1_1" index="1" speed="13.89" length="89.83" shape="375.09,414.09 464.91,414.09"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="89.84" shape="371.70,426.35 416.61,504.16"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="89.84" shape="368.93,427.95 413.84,505.76"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="89.83" shape="363.39,400.23 408.30,322.43"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="89.83" shape="366.16,401.83 411.07,324.03"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="97.22" shape="352.30,420.49 255.09,420.49"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="97.22" shape="352.30,417.29 255.09,417.29"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.89" length="89.83" shape="431.70,322.43 476.61,400.23"/>
        <lane id="B5A1_1" index="1" speed="13.89" length="89.83" shape="428.93,324.03 473.84,401.83"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="89.83" shape="416.61,327.23 371.70,405.03"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="89.83" shape="413.84,325.63 368.93,403.43"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="89.83" shape="435.09,306.97 524.91,306.97"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="89.83" shape="435.09,310.17 524.91,310.17"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="97.22" shape="412.00,307.51 363.39,223.31"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="97.22" shape="414.77,305.91 366.16,221.71"/>
    </edge>
    <edge id="B6A1" from="B6" to="A1" priority="-1">
        <lane id="B6A1_0" index="0" speed="13.89" length="89.83" shape="536.61,327.23 491.70,405.03"/>
        <lane id="B6A1_1" index="1" speed="13.89" length="89.83" shape="533.84,325.63 488.93,403.43"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="13.89" length="89.83" shape="551.70,322.43 596.61,400.23"/>
        <lane id="B6B1_1" index="1" speed="13.89" length="89.83" shape="548.93,324.03 593.84,401.83"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="89.83" shape="524.91,316.57 435.09,316.57"/>
        <lane id="B6B5_1" index="1" speed="13.89" length="89.83" shape="524.91,313.37 435.09,313.37"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="97.22" shape="539.69,302.71 588.30,218.51"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="97.22" shape="542.46,304.31 591.07,220.11"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="97.22" shape="704.91,420.49 607.70,420.49"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="97.22" shape="704.91,417.29 607.70,417.29"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="209.83" shape="716.61,431.15 611.70,612.88"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="209.83" shape="713.84,429.55 608.93,611.28"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="13.89" length="209.82" shape="708.30,405.03 603.39,223.31"/>
        <lane id="C1C6_1" index="1" speed="13.89" length="209.82" shape="711.07,403.43 606.16,221.71"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="97.22" shape="727.70,410.89 824.91,410.89"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="97.22" shape="727.70,414.09 824.91,414.09"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="97.22" shape="588.30,612.88 539.69,528.68"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="97.22" shape="591.07,611.28 542.46,527.08"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="209.83" shape="603.39,608.08 708.30,426.35"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="209.83" shape="606.16,609.68 711.07,427.95"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="209.83" shape="584.91,628.34 375.09,628.34"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="209.83" shape="584.91,625.14 375.09,625.14"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="97.22" shape="608.00,627.80 656.61,712.00"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="97.22" shape="605.23,629.40 653.84,713.60"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="97.22" shape="363.39,608.08 412.00,523.88"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="97.22" shape="366.16,609.68 414.77,525.48"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="209.83" shape="375.09,618.74 584.91,618.74"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="209.83" shape="375.09,621.94 584.91,621.94"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="209.83" shape="348.30,612.88 243.39,431.15"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="209.83" shape="351.07,611.28 246.16,429.55"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="97.22" shape="360.31,632.60 311.70,716.80"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="97.22" shape="357.54,631.00 308.93,715.20"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="97.22" shape="255.09,410.89 352.30,410.89"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="97.22" shape="255.09,414.09 352.30,414.09"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="209.83" shape="251.70,426.35 356.61,608.08"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="209.83" shape="248.93,427.95 353.84,609.68"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="209.82" shape="243.39,400.23 348.30,218.51"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="209.82" shape="246.16,401.83 351.07,220.11"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="97.22" shape="232.30,420.49 135.09,420.49"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="97.22" shape="232.30,417.29 135.09,417.29"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="97.22" shape="371.70,218.51 420.31,302.71"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="97.22" shape="368.93,220.11 417.54,304.31"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="209.82" shape="356.61,223.31 251.70,405.03"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="209.82" shape="353.84,221.71 248.93,403.43"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="209.83" shape="375.09,203.05 584.91,203.05"/>
        <lane id="C5C6_1" index="1" speed="13.89" length="209.83" shape="375.09,206.25 584.91,206.25"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="97.23" shape="352.00,203.59 303.39,119.38"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="97.23" shape="354.77,201.99 306.16,117.78"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="97.22" shape="596.61,223.31 548.00,307.51"/>
        <lane id="C6B6_1" index="1" speed="13.89" length="97.22" shape="593.84,221.71 545.23,305.91"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="13.89" length="209.82" shape="611.70,218.51 716.61,400.23"/>
        <lane id="C6C1_1" index="1" speed="13.89" length="209.82" shape="608.93,220.11 713.84,401.83"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="209.83" shape="584.91,212.65 375.09,212.65"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="209.83" shape="584.91,209.45 375.09,209.45"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="97.23" shape="599.69,198.79 648.30,114.58"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="97.23" shape="602.46,200.39 651.07,116.18"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="97.22" shape="824.91,420.49 727.70,420.49"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="97.22" shape="824.91,417.29 727.70,417.29"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="329.83" shape="836.61,431.15 671.70,716.80"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="329.83" shape="833.84,429.55 668.93,715.20"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" speed="13.89" length="329.83" shape="828.30,405.03 663.39,119.38"/>
        <lane id="D1D6_1" index="1" speed="13.89" length="329.83" shape="831.07,403.43 666.16,117.78"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="97.22" shape="847.70,410.89 944.91,410.89"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="97.22" shape="847.70,414.09 944.91,414.09"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="97.22" shape="648.30,716.80 599.69,632.60"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="97.22" shape="651.07,715.20 602.46,631.00"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="329.83" shape="663.39,712.00 828.30,426.35"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="329.83" shape="666.16,713.60 831.07,427.95"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="329.83" shape="644.91,732.26 315.09,732.26"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="329.83" shape="644.91,729.06 315.09,729.06"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="97.22" shape="668.00,731.72 716.61,815.92"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="97.22" shape="665.23,733.32 713.84,817.52"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="97.22" shape="303.39,712.00 352.00,627.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="97.22" shape="306.16,713.60 354.77,629.40"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="329.83" shape="315.09,722.66 644.91,722.66"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="329.83" shape="315.09,725.86 644.91,725.86"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="329.83" shape="288.30,716.80 123.39,431.15"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="329.83" shape="291.07,715.20 126.16,429.55"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="97.22" shape="300.31,736.52 251.70,820.72"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="97.22" shape="297.54,734.92 248.93,819.12"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="97.22" shape="135.09,410.89 232.30,410.89"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="97.22" shape="135.09,414.09 232.30,414.09"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="329.83" shape="131.70,426.35 296.61,712.00"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="329.83" shape="128.93,427.95 293.84,713.60"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="329.83" shape="123.39,400.23 288.30,114.58"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="329.83" shape="126.16,401.83 291.07,116.18"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="97.22" shape="112.30,420.49 15.09,420.49"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="97.22" shape="112.30,417.29 15.09,417.29"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="97.23" shape="311.70,114.58 360.31,198.79"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="97.23" shape="308.93,116.18 357.54,200.39"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="329.83" shape="296.61,119.38 131.70,405.03"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="329.83" shape="293.84,117.78 128.93,403.43"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="329.83" shape="315.08,99.12 644.92,99.12"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="329.83" shape="315.08,102.32 644.92,102.32"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="97.22" shape="292.00,99.66 243.39,15.46"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="97.22" shape="294.77,98.06 246.16,13.86"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="97.23" shape="656.61,119.38 608.00,203.59"/>
        <lane id="D6C6_1" index="1" speed="13.89" length="97.23" shape="653.84,117.78 605.23,201.99"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" speed="13.89" length="329.83" shape="671.70,114.58 836.61,400.23"/>
        <lane id="D6D1_1" index="1" speed="13.89" length="329.83" shape="668.93,116.18 833.84,401.83"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="329.83" shape="644.92,108.72 315.08,108.72"/>
        <lane id="D6D5_1" index="1" speed="13.89" length="329.83" shape="644.92,105.52 315.08,105.52"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="97.22" shape="659.69,94.86 708.30,10.66"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="97.22" shape="662.46,96.46 711.07,12.26"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="97.22" shape="944.91,420.49 847.70,420.49"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="97.22" shape="944.91,417.29 847.70,417.29"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="449.83" shape="956.61,431.15 731.70,820.72"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="449.83" shape="953.84,429.55 728.93,819.12"/>
    </edge>
    <edge id="E1E6" from="E1" to="E6" priority="-1">
        <lane id="E1E6_0" index="0" speed="13.89" length="449.83" shape="948.30,405.03 723.39,15.46"/>
        <lane id="E1E6_1" index="1" speed="13.89" length="449.83" shape="951.07,403.43 726.16,13.86"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="97.22" shape="708.30,820.72 659.69,736.52"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="97.22" shape="711.07,819.12 662.46,734.92"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="449.83" shape="723.39,815.92 948.30,426.35"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="449.83" shape="726.16,817.52 951.07,427.95"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="449.83" shape="704.91,836.18 255.09,836.18"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="449.83" shape="704.91,832.98 255.09,832.98"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="97.22" shape="243.39,815.92 292.00,731.72"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="97.22" shape="246.16,817.52 294.77,733.32"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="449.83" shape="255.09,826.58 704.91,826.58"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="449.83" shape="255.09,829.78 704.91,829.78"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="449.83" shape="228.30,820.72 3.39,431.15"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="449.83" shape="231.07,819.12 6.16,429.55"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="97.22" shape="15.09,410.89 112.30,410.89"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="97.22" shape="15.09,414.09 112.30,414.09"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="449.83" shape="11.70,426.35 236.61,815.92"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="449.83" shape="8.93,427.95 233.84,817.52"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="449.83" shape="3.39,400.23 228.30,10.66"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="449.83" shape="6.16,401.83 231.07,12.26"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="97.22" shape="251.70,10.66 300.31,94.86"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="97.22" shape="248.93,12.26 297.54,96.46"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="449.83" shape="236.61,15.46 11.70,405.03"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="449.83" shape="233.84,13.86 8.93,403.43"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="449.83" shape="255.09,-4.80 704.91,-4.80"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="449.83" shape="255.09,-1.60 704.91,-1.60"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="97.22" shape="716.61,15.46 668.00,99.66"/>
        <lane id="E6D6_1" index="1" speed="13.89" length="97.22" shape="713.84,13.86 665.23,98.06"/>
    </edge>
    <edge id="E6E1" from="E6" to="E1" priority="-1">
        <lane id="E6E1_0" index="0" speed="13.89" length="449.83" shape="731.70,10.66 956.61,400.23"/>
        <lane id="E6E1_1" index="1" speed="13.89" length="449.83" shape="728.93,12.26 953.84,401.83"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="449.83" shape="704.91,4.80 255.09,4.80"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="449.83" shape="704.91,1.60 255.09,1.60"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="18" state="rrrrrrrGGGGgggrrrrrrrrrrrrrrGGGGgggrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyygggrrrrrrrrrrrrrryyyygggrrrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrGGGrrrrrrrrrrrrrrrrrrGGGrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryyyrrrrrrrrrrrrrrrrrryyyrrrrrrr"/>
        <phase duration="18" state="rrrrrrrrrrrrrrGGGGgggrrrrrrrrrrrrrrGGGGggg"/>
        <phase duration="3"  state="rrrrrrrrrrrrrryyyygggrrrrrrrrrrrrrryyyyggg"/>
        <phase duration="6"  state="rrrrrrrrrrrrrrrrrrGGGrrrrrrrrrrrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrrryyyrrrrrrrrrrrrrrrrrryyy"/>
        <phase duration="18" state="GGGGgggrrrrrrrrrrrrrrGGGGgggrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygggrrrrrrrrrrrrrryyyygggrrrrrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGGGrrrrrrrrrrrrrrrrrrGGGrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyrrrrrrrrrrrrrrrrrryyyrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGggrrrrGGGggrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="rrrrrGGggrrrrrGGgg"/>
        <phase duration="3"  state="rrrrryyggrrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryyrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrrGGGggrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyy"/>
        <phase duration="37" state="GGggrrrrrGGggrrrrr"/>
        <phase duration="3"  state="yyggrrrrryyggrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rryyrrrrrrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGggrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrryyyyy"/>
        <phase duration="42" state="GGGggrrrrrGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGggrrrrGGGggrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="rrrrrGGggrrrrrGGgg"/>
        <phase duration="3"  state="rrrrryyggrrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryyrrrrrrryy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrryyyyyrrrrryyyyy"/>
        <phase duration="42" state="GGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrrGGGggrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrryyyyy"/>
        <phase duration="42" state="GGGggrrrrrGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrGyyy"/>
        <phase duration="42" state="rrrrGGgGrrr"/>
        <phase duration="3"  state="rrrryyyGrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgGGgg"/>
        <phase duration="3"  state="rrrrGyyyyyyy"/>
        <phase duration="42" state="GGGgGrrrrrrr"/>
        <phase duration="3"  state="yyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrr"/>
        <phase duration="42" state="GrrrrrrrGGg"/>
        <phase duration="3"  state="Grrrrrrryyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="480.00" y="415.69" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B6A1_0 B6A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_42_0 :A1_43_0 :A1_44_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_45_0 :A1_46_0 :A1_47_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_48_0 :A1_49_0 :A1_50_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_51_0 :A1_52_0 :A1_53_0 :A1_28_0 :A1_29_0 :A1_30_0 :A1_30_1 :A1_54_0 :A1_55_0 :A1_56_0 :A1_35_0 :A1_36_0 :A1_37_0 :A1_37_1 :A1_57_0 :A1_58_0 :A1_59_0" shape="482.00,431.95 493.09,425.56 492.42,423.63 492.59,422.96 493.09,422.48 493.92,422.19 495.09,422.09 495.09,409.29 493.09,408.91 492.59,408.42 492.42,407.75 492.59,406.88 493.09,405.83 482.00,399.43 480.67,400.97 480.00,401.16 479.33,400.97 478.67,400.39 478.00,399.43 466.91,405.83 467.58,407.75 467.41,408.42 466.91,408.91 466.08,409.19 464.91,409.29 464.91,422.09 466.91,422.48 467.41,422.96 467.58,423.63 467.41,424.50 466.91,425.56 478.00,431.95 479.33,430.42 480.00,430.22 480.67,430.42 481.33,430.99">
        <request index="0"  response="000000000000000000000000110000000100000000" foes="000000000000000000000000110000000100000000" cont="0"/>
        <request index="1"  response="011111101000000000000000110000011100000000" foes="011111101000000010000000110000011100000000" cont="0"/>
        <request index="2"  response="011110000111110000000001000000111100000000" foes="011111000111111110000011110000111100000000" cont="0"/>
        <request index="3"  response="011110000111110000000011000000111100000000" foes="011111000111111110000011110000111100000000" cont="0"/>
        <request index="4"  response="011110000111000001110011110001111100000000" foes="011110000111000001110111110001111100000000" cont="1"/>
        <request index="5"  response="011000000111000001100000001001111100000000" foes="011000000111000001100000001011111100000000" cont="1"/>
        <request index="6"  response="010000000100000001100000000000000000000000" foes="010000000100000001100000000000000000000000" cont="1"/>
        <request index="7"  response="000000000000000000000000000000000000000000" foes="000000000000000001100000001000000000000000" cont="0"/>
        <request index="8"  response="010000000000000000000000000000000000110000" foes="010000000100000001100000111000000000111111" cont="0"/>
        <request index="9"  response="001000000000000010000000000000000000110000" foes="001111111100000111100001111000000000111110" cont="0"/>
        <request index="10" response="001000000000000110000001000000000000110000" foes="001111111100000111100001111000000000111110" cont="0"/>
        <request index="11" response="001000000011100110000011000000000000110000" foes="001110000011101111100011111000000000111100" cont="1"/>
        <request index="12" response="001000000011000000000011000000000000110000" foes="001110000011000000010111111000000000110000" cont="1"/>
        <request index="13" response="001000000011000000000000000000000000100000" foes="001000000011000000000000000000000000100000" cont="1"/>
        <request index="14" response="000000000011000000000000000000000000000000" foes="000000000011000000010000000000000000000000" cont="0"/>
        <request index="15" response="000000000011000001100000000001111110100000" foes="001000000011000001110000000001111110100000" cont="0"/>
        <request index="16" response="000000001111000000000000000001111100011100" foes="111000001111000011110000000001111100011111" cont="0"/>
        <request index="17" response="000000001111000010000000000001111100011100" foes="111000001111000011110000000001111100011111" cont="0"/>
        <request index="18" response="000111001111000111100000000001111000011100" foes="000111011111000111110000000001111000011100" cont="1"/>
        <request index="19" response="000110000000100111100000000001100000011100" foes="000110000000101111110000000001100000011100" cont="1"/>
        <request index="20" response="000110000000000000000000000001000000010000" foes="000110000000000000000000000001000000010000" cont="1"/>
        <request index="21" response="000110000000100000000000000000000000000000" foes="000110000000100000000000000000000000000000" cont="0"/>
        <request index="22" response="000110000011100000000011111101000000000000" foes="000110000011100000000011111101000000010000" cont="0"/>
        <request index="23" response="001000000111100000000011110000111110000000" foes="011110000111100000000011111000111111110000" cont="0"/>
        <request index="24" response="011000000111100000000011110000111110000000" foes="011110000111100000000011111000111111110000" cont="0"/>
        <request index="25" response="011110001111100000000011110000111000001110" foes="111110001111100000000011110000111000001110" cont="1"/>
        <request index="26" response="000001001111100000000011000000111000001100" foes="000001011111100000000011000000111000001100" cont="1"/>
        <request index="27" response="000000000000000000000010000000100000001100" foes="000000000000000000000010000000100000001100" cont="1"/>
        <request index="28" response="000000000000000000000000000000000000000000" foes="000001000000000000000000000000000000001100" cont="0"/>
        <request index="29" response="000000000000000110000010000000000000000000" foes="000111000000000111111010000000100000001100" cont="0"/>
        <request index="30" response="000000000000000110000001000000000000010000" foes="001111000000000111110001111111100000111100" cont="0"/>
        <request index="31" response="001000000000000110000001000000000000110000" foes="001111000000000111110001111111100000111100" cont="0"/>
        <request index="32" response="011000000000000110000001000000011100110000" foes="011111000000000111100001110000011101111100" cont="1"/>
        <request index="33" response="011000000000000110000001000000011000000000" foes="111111000000000110000001110000011000000010" cont="1"/>
        <request index="34" response="000000000000000100000001000000011000000000" foes="000000000000000100000001000000011000000000" cont="1"/>
        <request index="35" response="000000000000000000000000000000011000000000" foes="000000000000000000000000000000011000000010" cont="0"/>
        <request index="36" response="000000001111110100000000000000011000001100" foes="000000001111110100000001000000011000001110" cont="0"/>
        <request index="37" response="000000001111100011100000000001111000000000" foes="000000001111100011111111000001111000011110" cont="0"/>
        <request index="38" response="000000001111100011100000000001111000010000" foes="000000001111100011111111000001111000011110" cont="0"/>
        <request index="39" response="000000001111000011100000111001111000111100" foes="000000001111000011100000111011111000111110" cont="1"/>
        <request index="40" response="000000001100000011100000110000000100111100" foes="000000001100000011100000110000000101111110" cont="1"/>
        <request index="41" response="000000001000000010000000110000000000000000" foes="000000001000000010000000110000000000000000" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="600.00" y="415.69" incLanes="C1B1_0 C1B1_1 B6B1_0 B6B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_19_0 :B1_20_0 :B1_5_0 :B1_6_0 :B1_21_0 :B1_22_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_23_0 :B1_24_0 :B1_14_0 :B1_15_0 :B1_15_1 :B1_25_0 :B1_26_0" shape="607.70,422.09 607.70,409.29 604.84,408.19 603.27,406.82 601.61,404.91 599.85,402.44 598.00,399.43 586.91,405.83 587.58,407.75 587.41,408.42 586.91,408.91 586.08,409.19 584.91,409.29 584.91,422.09 586.92,422.47 587.42,422.96 587.58,423.63 587.42,424.50 586.92,425.55 598.00,431.95 599.85,428.94 601.61,426.47 603.27,424.56 604.84,423.19 606.31,422.36">
        <request index="0"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111111000011000000" cont="0"/>
        <request index="2"  response="0100000000010000000" foes="0111111000011000000" cont="0"/>
        <request index="3"  response="0100000110010000000" foes="0111000110111000000" cont="1"/>
        <request index="4"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="5"  response="0000000110000000000" foes="0000000110000000000" cont="0"/>
        <request index="6"  response="0000001110000001110" foes="1100001110000001110" cont="0"/>
        <request index="7"  response="0011001110000001110" foes="0011011110000001110" cont="1"/>
        <request index="8"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="9"  response="0000000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0000000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="11" response="0100000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="12" response="0100000000010000110" foes="1111000000011000110" cont="1"/>
        <request index="13" response="0000000000010000110" foes="0000000000010000110" cont="1"/>
        <request index="14" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="16" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="17" response="0000001110001001110" foes="0000001110001011110" cont="1"/>
        <request index="18" response="0000001000001000000" foes="0000001000001000000" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="540.00" y="519.62" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_18_0 :B2_19_0 :B2_5_0 :B2_6_0 :B2_20_0 :B2_21_0 :B2_9_0 :B2_10_0 :B2_10_1 :B2_22_0 :B2_23_0 :B2_14_0 :B2_15_0 :B2_24_0 :B2_25_0" shape="538.31,529.48 549.39,523.08 548.91,520.06 549.31,518.02 550.14,515.62 551.40,512.87 553.09,509.75 542.00,503.36 540.67,504.89 540.00,505.09 539.33,504.89 538.67,504.32 538.00,503.36 526.91,509.75 527.58,511.68 527.42,512.35 526.92,512.83 526.08,513.12 524.92,513.22 524.92,526.02 528.45,526.12 531.47,526.40 533.96,526.89 535.93,527.56 537.38,528.43">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="010000000000000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="010000110010000000" foes="011000110111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001110" foes="110001110000001110" cont="0"/>
        <request index="7"  response="001001110000001110" foes="001011110000001110" cont="1"/>
        <request index="8"  response="001000000000001000" foes="001000000000001000" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="000000000010000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="010000000010000110" foes="111000000011000110" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001110000001110" foes="000001110110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110001011110" cont="1"/>
        <request index="17" response="000001000001000000" foes="000001000001000000" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="420.00" y="519.62" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_18_0 :B3_19_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_20_0 :B3_21_0 :B3_9_0 :B3_10_0 :B3_22_0 :B3_23_0 :B3_13_0 :B3_14_0 :B3_14_1 :B3_24_0 :B3_25_0" shape="435.08,526.02 435.08,513.22 433.08,512.83 432.58,512.35 432.42,511.68 432.59,510.81 433.09,509.75 422.00,503.36 420.67,504.89 420.00,505.09 419.33,504.89 418.67,504.32 418.00,503.36 406.91,509.75 408.60,512.87 409.86,515.62 410.69,518.02 411.09,520.06 411.06,521.75 410.61,523.08 421.69,529.48 424.07,527.56 426.04,526.89 428.53,526.40 431.55,526.12">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011100000011100000" foes="011101100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="1"/>
        <request index="3"  response="010000010000000000" foes="010000010000000000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="5"  response="000000000000000100" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001100100000000100" foes="001101110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011100000" foes="011100000011101100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="1"/>
        <request index="12" response="000000000010000010" foes="000000000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="14" response="000000100000000000" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000100001100100" foes="000000110001101110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="360.00" y="415.69" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_20_0 :B4_21_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_22_0 :B4_23_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_24_0 :B4_25_0 :B4_15_0 :B4_16_0 :B4_16_1 :B4_26_0 :B4_27_0" shape="362.00,431.95 373.08,425.55 372.42,423.63 372.58,422.96 373.08,422.47 373.92,422.19 375.09,422.09 375.09,409.29 373.09,408.91 372.59,408.42 372.42,407.75 372.59,406.88 373.09,405.83 362.00,399.43 360.15,402.44 358.39,404.91 356.73,406.82 355.16,408.19 353.69,409.02 352.30,409.29 352.30,422.09 355.16,423.19 356.73,424.56 358.39,426.47 360.15,428.94">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="420.00" y="311.77" incLanes="A1B5_0 A1B5_1 B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_20_0 :B5_21_0 :B5_5_0 :B5_6_0 :B5_6_1 :B5_22_0 :B5_23_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_24_0 :B5_25_0 :B5_15_0 :B5_16_0 :B5_16_1 :B5_26_0 :B5_27_0" shape="422.00,328.03 433.09,321.63 432.42,319.71 432.59,319.04 433.09,318.55 433.92,318.27 435.09,318.17 435.09,305.37 431.55,305.27 428.54,304.99 426.04,304.50 424.07,303.83 422.62,302.96 421.69,301.91 410.61,308.31 411.09,311.33 410.69,313.37 409.86,315.77 408.60,318.52 406.91,321.63 418.00,328.03 419.33,326.49 420.00,326.30 420.67,326.49 421.33,327.07">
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
    <junction id="B6" type="traffic_light" x="540.00" y="311.77" incLanes="B1B6_0 B1B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A1B6_0 A1B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_19_0 :B6_20_0 :B6_5_0 :B6_6_0 :B6_6_1 :B6_21_0 :B6_22_0 :B6_10_0 :B6_11_0 :B6_23_0 :B6_24_0 :B6_14_0 :B6_15_0 :B6_15_1 :B6_25_0 :B6_26_0" shape="542.00,328.03 553.09,321.63 551.40,318.52 550.14,315.77 549.31,313.37 548.91,311.33 548.94,309.64 549.39,308.31 538.31,301.91 535.93,303.83 533.96,304.50 531.46,304.99 528.45,305.27 524.91,305.37 524.91,318.17 526.91,318.55 527.41,319.04 527.58,319.71 527.41,320.58 526.91,321.63 538.00,328.03 539.33,326.49 540.00,326.30 540.67,326.49 541.33,327.07">
        <request index="0"  response="0000000000011000000" foes="0000000000011000000" cont="0"/>
        <request index="1"  response="0111100000111000000" foes="0111111000111000000" cont="0"/>
        <request index="2"  response="0111100000111000000" foes="0111111000111000000" cont="0"/>
        <request index="3"  response="0111000100111000000" foes="0111000101111000000" cont="1"/>
        <request index="4"  response="0100000100000000000" foes="0100000100000000000" cont="1"/>
        <request index="5"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="6"  response="0000000000000001000" foes="1100001100000001111" cont="0"/>
        <request index="7"  response="0000001000000001000" foes="1100001100000001111" cont="0"/>
        <request index="8"  response="0011001000000001000" foes="0011011100000001110" cont="1"/>
        <request index="9"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="10" response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="11" response="0111000000111000000" foes="0111000000111011000" cont="0"/>
        <request index="12" response="0111000000111000110" foes="1111000000111000110" cont="1"/>
        <request index="13" response="0000000000100000110" foes="0000000000100000110" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111100001110" cont="0"/>
        <request index="16" response="0000001000000001000" foes="0000001111100001110" cont="0"/>
        <request index="17" response="0000001000011001000" foes="0000001100011011110" cont="1"/>
        <request index="18" response="0000001000011000000" foes="0000001000011000000" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="720.00" y="415.69" incLanes="D1C1_0 D1C1_1 C6C1_0 C6C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_19_0 :C1_20_0 :C1_5_0 :C1_6_0 :C1_21_0 :C1_22_0 :C1_9_0 :C1_10_0 :C1_10_1 :C1_23_0 :C1_24_0 :C1_14_0 :C1_15_0 :C1_15_1 :C1_25_0 :C1_26_0" shape="727.70,422.09 727.70,409.29 724.84,408.19 723.27,406.82 721.61,404.91 719.85,402.44 718.00,399.43 706.91,405.83 707.58,407.75 707.41,408.42 706.91,408.91 706.08,409.19 704.91,409.29 704.91,422.09 706.91,422.47 707.41,422.96 707.58,423.63 707.41,424.50 706.92,425.55 718.00,431.95 719.85,428.94 721.61,426.47 723.27,424.56 724.84,423.19 726.31,422.36">
        <request index="0"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111111000011000000" cont="0"/>
        <request index="2"  response="0100000000010000000" foes="0111111000011000000" cont="0"/>
        <request index="3"  response="0100000110010000000" foes="0111000110111000000" cont="1"/>
        <request index="4"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="5"  response="0000000110000000000" foes="0000000110000000000" cont="0"/>
        <request index="6"  response="0000001110000001110" foes="1100001110000001110" cont="0"/>
        <request index="7"  response="0011001110000001110" foes="0011011110000001110" cont="1"/>
        <request index="8"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="9"  response="0000000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0000000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="11" response="0100000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="12" response="0100000000010000110" foes="1111000000011000110" cont="1"/>
        <request index="13" response="0000000000010000110" foes="0000000000010000110" cont="1"/>
        <request index="14" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="16" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="17" response="0000001110001001110" foes="0000001110001011110" cont="1"/>
        <request index="18" response="0000001000001000000" foes="0000001000001000000" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="600.00" y="623.54" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_18_0 :C2_19_0 :C2_5_0 :C2_6_0 :C2_20_0 :C2_21_0 :C2_9_0 :C2_10_0 :C2_10_1 :C2_22_0 :C2_23_0 :C2_14_0 :C2_15_0 :C2_24_0 :C2_25_0" shape="598.31,633.40 609.39,627.00 608.91,623.98 609.31,621.94 610.14,619.54 611.40,616.79 613.09,613.68 602.00,607.28 600.67,608.82 600.00,609.01 599.33,608.82 598.67,608.24 598.00,607.28 586.91,613.68 587.58,615.60 587.41,616.27 586.91,616.76 586.08,617.04 584.91,617.14 584.91,629.94 588.45,630.04 591.46,630.32 593.96,630.81 595.93,631.48 597.38,632.35">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="010000000000000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="010000000010000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="010000110010000000" foes="011000110111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001110" foes="110001110000001110" cont="0"/>
        <request index="7"  response="001001110000001110" foes="001011110000001110" cont="1"/>
        <request index="8"  response="001000000000001000" foes="001000000000001000" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="000000000010000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="010000000010000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="010000000010000110" foes="111000000011000110" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001110000001110" foes="000001110110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110001011110" cont="1"/>
        <request index="17" response="000001000001000000" foes="000001000001000000" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="360.00" y="623.54" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_19_0 :C3_20_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_21_0 :C3_22_0 :C3_9_0 :C3_10_0 :C3_10_1 :C3_23_0 :C3_24_0 :C3_14_0 :C3_15_0 :C3_15_1 :C3_25_0 :C3_26_0" shape="375.09,629.94 375.09,617.14 373.09,616.76 372.59,616.27 372.42,615.60 372.59,614.73 373.09,613.68 362.00,607.28 360.67,608.82 360.00,609.01 359.33,608.82 358.67,608.24 358.00,607.28 346.91,613.68 348.60,616.79 349.86,619.54 350.69,621.94 351.09,623.98 351.06,625.67 350.61,627.00 361.69,633.40 364.07,631.48 366.04,630.81 368.54,630.32 371.55,630.04">
        <request index="0"  response="0000000000001100000" foes="0000000000001100000" cont="0"/>
        <request index="1"  response="0111000000011100000" foes="0111011000011100000" cont="0"/>
        <request index="2"  response="0111000110011100000" foes="0111000110111100000" cont="1"/>
        <request index="3"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="4"  response="0000000000000000000" foes="0000000110000000000" cont="0"/>
        <request index="5"  response="0000000000000000100" foes="1100001110000000111" cont="0"/>
        <request index="6"  response="0000001000000000100" foes="1100001110000000111" cont="0"/>
        <request index="7"  response="0011001000000000100" foes="0011011110000000110" cont="1"/>
        <request index="8"  response="0011000000000000100" foes="0011000000000000100" cont="1"/>
        <request index="9"  response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="11" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="12" response="0111000000011100010" foes="1111000000011100010" cont="1"/>
        <request index="13" response="0000000000010000010" foes="0000000000010000010" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111110000110" cont="0"/>
        <request index="16" response="0000001000000000100" foes="0000001111110000110" cont="0"/>
        <request index="17" response="0000001000001100100" foes="0000001110001101110" cont="1"/>
        <request index="18" response="0000001000001100000" foes="0000001000001100000" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="240.00" y="415.69" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_19_0 :C4_20_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_21_0 :C4_22_0 :C4_9_0 :C4_10_0 :C4_10_1 :C4_23_0 :C4_24_0 :C4_14_0 :C4_15_0 :C4_15_1 :C4_25_0 :C4_26_0" shape="242.00,431.95 253.08,425.55 252.42,423.63 252.59,422.96 253.09,422.47 253.92,422.19 255.09,422.09 255.09,409.29 253.09,408.91 252.59,408.42 252.42,407.75 252.59,406.88 253.09,405.83 242.00,399.43 240.15,402.44 238.39,404.91 236.73,406.82 235.16,408.19 233.69,409.02 232.30,409.29 232.30,422.09 235.16,423.19 236.73,424.56 238.39,426.47 240.15,428.94">
        <request index="0"  response="0000000000001100000" foes="0000000000001100000" cont="0"/>
        <request index="1"  response="0111000000011100000" foes="0111011000011100000" cont="0"/>
        <request index="2"  response="0111000110011100000" foes="0111000110111100000" cont="1"/>
        <request index="3"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="4"  response="0000000000000000000" foes="0000000110000000000" cont="0"/>
        <request index="5"  response="0000000000000000100" foes="1100001110000000111" cont="0"/>
        <request index="6"  response="0000001000000000100" foes="1100001110000000111" cont="0"/>
        <request index="7"  response="0011001000000000100" foes="0011011110000000110" cont="1"/>
        <request index="8"  response="0011000000000000100" foes="0011000000000000100" cont="1"/>
        <request index="9"  response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="11" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="12" response="0111000000011100010" foes="1111000000011100010" cont="1"/>
        <request index="13" response="0000000000010000010" foes="0000000000010000010" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111110000110" cont="0"/>
        <request index="16" response="0000001000000000100" foes="0000001111110000110" cont="0"/>
        <request index="17" response="0000001000001100100" foes="0000001110001101110" cont="1"/>
        <request index="18" response="0000001000001100000" foes="0000001000001100000" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="360.00" y="207.85" incLanes="B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_19_0 :C5_20_0 :C5_5_0 :C5_6_0 :C5_6_1 :C5_21_0 :C5_22_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_23_0 :C5_24_0 :C5_15_0 :C5_16_0 :C5_25_0 :C5_26_0" shape="362.00,224.11 373.09,217.71 372.42,215.79 372.59,215.12 373.09,214.63 373.92,214.35 375.09,214.25 375.09,201.45 371.55,201.35 368.54,201.07 366.04,200.58 364.07,199.91 362.62,199.04 361.70,197.99 350.61,204.39 351.09,207.41 350.69,209.45 349.86,211.85 348.60,214.60 346.91,217.71 358.00,224.11 359.33,222.57 360.00,222.38 360.67,222.57 361.33,223.15">
        <request index="0"  response="0000000000000000000" foes="0000000000011000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111110000111000000" cont="0"/>
        <request index="2"  response="0100000000100000000" foes="0111110000111000000" cont="0"/>
        <request index="3"  response="0100001100100000000" foes="0110001101111000000" cont="1"/>
        <request index="4"  response="0100001100000000000" foes="0100001100000000000" cont="1"/>
        <request index="5"  response="0000001100000000000" foes="0000001100000000000" cont="0"/>
        <request index="6"  response="0000011100000001111" foes="1100011100000001111" cont="0"/>
        <request index="7"  response="0000011100000001111" foes="1100011100000001111" cont="0"/>
        <request index="8"  response="0010011100000001110" foes="0010111100000001110" cont="1"/>
        <request index="9"  response="0010000000000001000" foes="0010000000000001000" cont="1"/>
        <request index="10" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="11" response="0000000000100000000" foes="0110000000111111000" cont="0"/>
        <request index="12" response="0100000000100000000" foes="0110000000111111000" cont="0"/>
        <request index="13" response="0100000000100000110" foes="1110000000111000110" cont="1"/>
        <request index="14" response="0000000000100000110" foes="0000000000100000110" cont="1"/>
        <request index="15" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="16" response="0000011100000001110" foes="0000011101100001110" cont="0"/>
        <request index="17" response="0000011100011001110" foes="0000011100011011110" cont="1"/>
        <request index="18" response="0000010000011000000" foes="0000010000011000000" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="600.00" y="207.85" incLanes="C1C6_0 C1C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_20_0 :C6_21_0 :C6_5_0 :C6_6_0 :C6_6_1 :C6_22_0 :C6_23_0 :C6_10_0 :C6_11_0 :C6_11_1 :C6_24_0 :C6_25_0 :C6_15_0 :C6_16_0 :C6_16_1 :C6_26_0 :C6_27_0" shape="602.00,224.11 613.09,217.71 611.40,214.60 610.14,211.85 609.31,209.45 608.91,207.41 608.94,205.72 609.39,204.39 598.30,197.99 595.93,199.91 593.96,200.58 591.46,201.07 588.45,201.35 584.91,201.45 584.91,214.25 586.91,214.63 587.41,215.12 587.58,215.79 587.41,216.66 586.91,217.71 598.00,224.11 599.33,222.57 600.00,222.38 600.67,222.57 601.33,223.15">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="840.00" y="415.69" incLanes="E1D1_0 E1D1_1 D6D1_0 D6D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_19_0 :D1_20_0 :D1_5_0 :D1_6_0 :D1_21_0 :D1_22_0 :D1_9_0 :D1_10_0 :D1_10_1 :D1_23_0 :D1_24_0 :D1_14_0 :D1_15_0 :D1_15_1 :D1_25_0 :D1_26_0" shape="847.70,422.09 847.70,409.29 844.84,408.19 843.27,406.82 841.61,404.91 839.85,402.44 838.00,399.43 826.91,405.83 827.58,407.75 827.41,408.42 826.91,408.91 826.08,409.19 824.91,409.29 824.91,422.09 826.91,422.47 827.41,422.96 827.58,423.63 827.41,424.50 826.91,425.55 838.00,431.95 839.85,428.94 841.61,426.47 843.27,424.56 844.84,423.19 846.31,422.36">
        <request index="0"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111111000011000000" cont="0"/>
        <request index="2"  response="0100000000010000000" foes="0111111000011000000" cont="0"/>
        <request index="3"  response="0100000110010000000" foes="0111000110111000000" cont="1"/>
        <request index="4"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="5"  response="0000000110000000000" foes="0000000110000000000" cont="0"/>
        <request index="6"  response="0000001110000001110" foes="1100001110000001110" cont="0"/>
        <request index="7"  response="0011001110000001110" foes="0011011110000001110" cont="1"/>
        <request index="8"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="9"  response="0000000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0000000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="11" response="0100000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="12" response="0100000000010000110" foes="1111000000011000110" cont="1"/>
        <request index="13" response="0000000000010000110" foes="0000000000010000110" cont="1"/>
        <request index="14" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="16" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="17" response="0000001110001001110" foes="0000001110001011110" cont="1"/>
        <request index="18" response="0000001000001000000" foes="0000001000001000000" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="660.00" y="727.46" incLanes="E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_19_0 :D2_20_0 :D2_5_0 :D2_6_0 :D2_21_0 :D2_22_0 :D2_9_0 :D2_10_0 :D2_10_1 :D2_23_0 :D2_24_0 :D2_14_0 :D2_15_0 :D2_15_1 :D2_25_0 :D2_26_0" shape="658.31,737.32 669.39,730.92 668.91,727.90 669.31,725.86 670.14,723.46 671.40,720.71 673.09,717.60 662.00,711.20 660.67,712.74 660.00,712.93 659.33,712.74 658.67,712.16 658.00,711.20 646.91,717.60 647.58,719.52 647.41,720.19 646.91,720.68 646.08,720.96 644.91,721.06 644.91,733.86 648.45,733.96 651.46,734.24 653.96,734.73 655.93,735.40 657.38,736.27">
        <request index="0"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111111000011000000" cont="0"/>
        <request index="2"  response="0100000000010000000" foes="0111111000011000000" cont="0"/>
        <request index="3"  response="0100000110010000000" foes="0111000110111000000" cont="1"/>
        <request index="4"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="5"  response="0000000110000000000" foes="0000000110000000000" cont="0"/>
        <request index="6"  response="0000001110000001110" foes="1100001110000001110" cont="0"/>
        <request index="7"  response="0011001110000001110" foes="0011011110000001110" cont="1"/>
        <request index="8"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="9"  response="0000000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0000000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="11" response="0100000000010000000" foes="0111000000011111000" cont="0"/>
        <request index="12" response="0100000000010000110" foes="1111000000011000110" cont="1"/>
        <request index="13" response="0000000000010000110" foes="0000000000010000110" cont="1"/>
        <request index="14" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="16" response="0000001111000001110" foes="0000001111110001110" cont="0"/>
        <request index="17" response="0000001110001001110" foes="0000001110001011110" cont="1"/>
        <request index="18" response="0000001000001000000" foes="0000001000001000000" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="300.00" y="727.46" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1 E3D3_0 E3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_19_0 :D3_20_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_21_0 :D3_22_0 :D3_9_0 :D3_10_0 :D3_10_1 :D3_23_0 :D3_24_0 :D3_14_0 :D3_15_0 :D3_15_1 :D3_25_0 :D3_26_0" shape="315.09,733.86 315.09,721.06 313.09,720.68 312.59,720.19 312.42,719.52 312.59,718.65 313.09,717.60 302.00,711.20 300.67,712.74 300.00,712.93 299.33,712.74 298.67,712.16 298.00,711.20 286.91,717.60 288.60,720.71 289.86,723.46 290.69,725.86 291.09,727.90 291.06,729.59 290.61,730.92 301.69,737.32 304.07,735.40 306.04,734.73 308.54,734.24 311.55,733.96">
        <request index="0"  response="0000000000001100000" foes="0000000000001100000" cont="0"/>
        <request index="1"  response="0111000000011100000" foes="0111011000011100000" cont="0"/>
        <request index="2"  response="0111000110011100000" foes="0111000110111100000" cont="1"/>
        <request index="3"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="4"  response="0000000000000000000" foes="0000000110000000000" cont="0"/>
        <request index="5"  response="0000000000000000100" foes="1100001110000000111" cont="0"/>
        <request index="6"  response="0000001000000000100" foes="1100001110000000111" cont="0"/>
        <request index="7"  response="0011001000000000100" foes="0011011110000000110" cont="1"/>
        <request index="8"  response="0011000000000000100" foes="0011000000000000100" cont="1"/>
        <request index="9"  response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="11" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="12" response="0111000000011100010" foes="1111000000011100010" cont="1"/>
        <request index="13" response="0000000000010000010" foes="0000000000010000010" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111110000110" cont="0"/>
        <request index="16" response="0000001000000000100" foes="0000001111110000110" cont="0"/>
        <request index="17" response="0000001000001100100" foes="0000001110001101110" cont="1"/>
        <request index="18" response="0000001000001100000" foes="0000001000001100000" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="120.00" y="415.69" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1 E4D4_0 E4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_19_0 :D4_20_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_21_0 :D4_22_0 :D4_9_0 :D4_10_0 :D4_10_1 :D4_23_0 :D4_24_0 :D4_14_0 :D4_15_0 :D4_15_1 :D4_25_0 :D4_26_0" shape="122.00,431.95 133.09,425.55 132.42,423.63 132.59,422.96 133.09,422.47 133.92,422.19 135.09,422.09 135.09,409.29 133.09,408.91 132.59,408.42 132.42,407.75 132.59,406.88 133.09,405.83 122.00,399.43 120.15,402.44 118.39,404.91 116.73,406.82 115.16,408.19 113.69,409.02 112.30,409.29 112.30,422.09 115.16,423.19 116.73,424.56 118.39,426.47 120.15,428.94">
        <request index="0"  response="0000000000001100000" foes="0000000000001100000" cont="0"/>
        <request index="1"  response="0111000000011100000" foes="0111011000011100000" cont="0"/>
        <request index="2"  response="0111000110011100000" foes="0111000110111100000" cont="1"/>
        <request index="3"  response="0100000110000000000" foes="0100000110000000000" cont="1"/>
        <request index="4"  response="0000000000000000000" foes="0000000110000000000" cont="0"/>
        <request index="5"  response="0000000000000000100" foes="1100001110000000111" cont="0"/>
        <request index="6"  response="0000001000000000100" foes="1100001110000000111" cont="0"/>
        <request index="7"  response="0011001000000000100" foes="0011011110000000110" cont="1"/>
        <request index="8"  response="0011000000000000100" foes="0011000000000000100" cont="1"/>
        <request index="9"  response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="10" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="11" response="0111000000011110000" foes="0111000000011111100" cont="0"/>
        <request index="12" response="0111000000011100010" foes="1111000000011100010" cont="1"/>
        <request index="13" response="0000000000010000010" foes="0000000000010000010" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111110000110" cont="0"/>
        <request index="16" response="0000001000000000100" foes="0000001111110000110" cont="0"/>
        <request index="17" response="0000001000001100100" foes="0000001110001101110" cont="1"/>
        <request index="18" response="0000001000001100000" foes="0000001000001100000" cont="1"/>
    </junction>
    <junction id="D5" type="traffic_light" x="300.00" y="103.92" incLanes="C5D5_0 C5D5_1 D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_19_0 :D5_20_0 :D5_5_0 :D5_6_0 :D5_6_1 :D5_21_0 :D5_22_0 :D5_10_0 :D5_11_0 :D5_11_1 :D5_23_0 :D5_24_0 :D5_15_0 :D5_16_0 :D5_25_0 :D5_26_0" shape="302.00,120.18 313.09,113.78 312.42,111.86 312.58,111.19 313.08,110.70 313.92,110.42 315.08,110.32 315.08,97.52 311.55,97.42 308.53,97.14 306.04,96.65 304.07,95.98 302.62,95.11 301.69,94.06 290.61,100.46 291.09,103.48 290.69,105.52 289.86,107.92 288.60,110.67 286.91,113.78 298.00,120.18 299.33,118.64 300.00,118.45 300.67,118.64 301.33,119.22">
        <request index="0"  response="0000000000000000000" foes="0000000000011000000" cont="0"/>
        <request index="1"  response="0100000000000000000" foes="0111110000111000000" cont="0"/>
        <request index="2"  response="0100000000100000000" foes="0111110000111000000" cont="0"/>
        <request index="3"  response="0100001100100000000" foes="0110001101111000000" cont="1"/>
        <request index="4"  response="0100001100000000000" foes="0100001100000000000" cont="1"/>
        <request index="5"  response="0000001100000000000" foes="0000001100000000000" cont="0"/>
        <request index="6"  response="0000011100000001111" foes="1100011100000001111" cont="0"/>
        <request index="7"  response="0000011100000001111" foes="1100011100000001111" cont="0"/>
        <request index="8"  response="0010011100000001110" foes="0010111100000001110" cont="1"/>
        <request index="9"  response="0010000000000001000" foes="0010000000000001000" cont="1"/>
        <request index="10" response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="11" response="0000000000100000000" foes="0110000000111111000" cont="0"/>
        <request index="12" response="0100000000100000000" foes="0110000000111111000" cont="0"/>
        <request index="13" response="0100000000100000110" foes="1110000000111000110" cont="1"/>
        <request index="14" response="0000000000100000110" foes="0000000000100000110" cont="1"/>
        <request index="15" response="0000000000000000110" foes="0000000000000000110" cont="0"/>
        <request index="16" response="0000011100000001110" foes="0000011101100001110" cont="0"/>
        <request index="17" response="0000011100011001110" foes="0000011100011011110" cont="1"/>
        <request index="18" response="0000010000011000000" foes="0000010000011000000" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="660.00" y="103.92" incLanes="D1D6_0 D1D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_19_0 :D6_20_0 :D6_5_0 :D6_6_0 :D6_6_1 :D6_21_0 :D6_22_0 :D6_10_0 :D6_11_0 :D6_23_0 :D6_24_0 :D6_14_0 :D6_15_0 :D6_15_1 :D6_25_0 :D6_26_0" shape="662.00,120.18 673.09,113.78 671.40,110.67 670.14,107.92 669.31,105.52 668.91,103.48 668.94,101.79 669.39,100.46 658.31,94.06 655.93,95.98 653.96,96.65 651.47,97.14 648.45,97.42 644.92,97.52 644.92,110.32 646.92,110.70 647.42,111.19 647.58,111.86 647.42,112.73 646.91,113.78 658.00,120.18 659.33,118.64 660.00,118.45 660.67,118.64 661.33,119.22">
        <request index="0"  response="0000000000011000000" foes="0000000000011000000" cont="0"/>
        <request index="1"  response="0111100000111000000" foes="0111111000111000000" cont="0"/>
        <request index="2"  response="0111100000111000000" foes="0111111000111000000" cont="0"/>
        <request index="3"  response="0111000100111000000" foes="0111000101111000000" cont="1"/>
        <request index="4"  response="0100000100000000000" foes="0100000100000000000" cont="1"/>
        <request index="5"  response="0000000000000000000" foes="0000000000000000000" cont="0"/>
        <request index="6"  response="0000000000000001000" foes="1100001100000001111" cont="0"/>
        <request index="7"  response="0000001000000001000" foes="1100001100000001111" cont="0"/>
        <request index="8"  response="0011001000000001000" foes="0011011100000001110" cont="1"/>
        <request index="9"  response="0011000000000001000" foes="0011000000000001000" cont="1"/>
        <request index="10" response="0011000000000000000" foes="0011000000000000000" cont="0"/>
        <request index="11" response="0111000000111000000" foes="0111000000111011000" cont="0"/>
        <request index="12" response="0111000000111000110" foes="1111000000111000110" cont="1"/>
        <request index="13" response="0000000000100000110" foes="0000000000100000110" cont="1"/>
        <request index="14" response="0000000000000000000" foes="0000000000000000110" cont="0"/>
        <request index="15" response="0000001000000000000" foes="0000001111100001110" cont="0"/>
        <request index="16" response="0000001000000001000" foes="0000001111100001110" cont="0"/>
        <request index="17" response="0000001000011001000" foes="0000001100011011110" cont="1"/>
        <request index="18" response="0000001000011000000" foes="0000001000011000000" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="960.00" y="415.69" incLanes="E6E1_0 E6E1_1 D1E1_0 D1E1_1 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_0_1 :E1_12_0 :E1_13_0 :E1_4_0 :E1_4_1 :E1_6_0 :E1_14_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_15_0" shape="958.00,399.43 946.91,405.83 947.58,407.75 947.41,408.42 946.91,408.91 946.08,409.19 944.91,409.29 944.91,422.09 946.91,422.47 947.41,422.96 947.58,423.63 947.41,424.50 946.91,425.55 958.00,431.95 960.61,426.53 962.17,421.11 962.70,415.69 962.17,410.27 960.61,404.85">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="720.00" y="831.38" incLanes="E1E2_0 E1E2_1 D2E2_0 D2E2_1 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_0_1 :E2_12_0 :E2_13_0 :E2_4_0 :E2_4_1 :E2_6_0 :E2_14_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_15_0" shape="733.09,821.52 722.00,815.12 720.67,816.66 720.00,816.85 719.33,816.66 718.67,816.08 718.00,815.12 706.91,821.52 707.58,823.44 707.41,824.11 706.91,824.60 706.08,824.88 704.91,824.98 704.91,837.78 710.91,837.33 716.39,835.97 721.35,833.71 725.78,830.55 729.69,826.49">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="240.00" y="831.38" incLanes="E2E3_0 E2E3_1 D3E3_0 D3E3_1 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_0_1 :E3_11_0 :E3_12_0 :E3_4_0 :E3_5_0 :E3_13_0 :E3_7_0 :E3_8_0 :E3_8_1 :E3_14_0" shape="255.09,837.78 255.09,824.98 253.09,824.60 252.59,824.11 252.42,823.44 252.59,822.57 253.09,821.52 242.00,815.12 240.67,816.66 240.00,816.85 239.33,816.66 238.67,816.08 238.00,815.12 226.91,821.52 230.31,826.49 234.22,830.55 238.65,833.71 243.61,835.97 249.09,837.33">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01100000000" foes="01101100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00000000100" foes="00000000100" cont="1"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="0.00" y="415.69" incLanes="E3E4_0 E3E4_1 D4E4_0 D4E4_1 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_0_1 :E4_12_0 :E4_13_0 :E4_4_0 :E4_4_1 :E4_6_0 :E4_14_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_15_0" shape="2.00,431.95 13.09,425.55 12.42,423.63 12.59,422.96 13.09,422.47 13.92,422.19 15.09,422.09 15.09,409.29 13.09,408.91 12.59,408.42 12.42,407.75 12.59,406.88 13.09,405.83 2.00,399.43 -0.61,404.85 -2.17,410.27 -2.70,415.69 -2.17,421.11 -0.61,426.53">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="E5" type="traffic_light" x="240.00" y="0.00" incLanes="D5E5_0 D5E5_1 E6E5_0 E6E5_1 E4E5_0 E4E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_2_0 :E5_12_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_13_0 :E5_8_0 :E5_8_1 :E5_14_0 :E5_15_0" shape="242.00,16.26 253.09,9.86 252.42,7.94 252.59,7.27 253.09,6.78 253.92,6.50 255.09,6.40 255.09,-6.40 249.09,-5.95 243.61,-4.59 238.65,-2.33 234.22,0.83 230.31,4.89 226.91,9.86 238.00,16.26 239.33,14.72 240.00,14.53 240.67,14.72 241.33,15.30">
        <request index="0"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="1"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="2"  response="011101100000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="1"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="720.00" y="0.00" incLanes="E1E6_0 E1E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_11_0 :E6_4_0 :E6_4_1 :E6_12_0 :E6_13_0 :E6_8_0 :E6_9_0 :E6_14_0" shape="722.00,16.26 733.09,9.86 729.69,4.89 725.78,0.83 721.35,-2.33 716.39,-4.59 710.91,-5.95 704.91,-6.40 704.91,6.40 706.91,6.78 707.41,7.27 707.58,7.94 707.41,8.81 706.91,9.86 718.00,16.26 719.33,14.72 720.00,14.53 720.67,14.72 721.33,15.30">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="3"  response="01000110000" foes="01000110000" cont="1"/>
        <request index="4"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="5"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="6"  response="00000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="00000000110" foes="00000000110" cont="1"/>
        <request index="8"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="9"  response="00001110110" foes="00001111110" cont="0"/>
        <request index="10" response="00001000000" foes="00001000000" cont="1"/>
    </junction>

    <junction id=":A1_42_0" type="internal" x="483.71" y="423.91" incLanes=":A1_4_0 B5A1_0 B5A1_1" intLanes=":A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_29_0 :A1_30_0 :A1_30_1 :A1_32_0 :A1_37_0 :A1_37_1 :A1_39_0 :A1_40_0"/>
    <junction id=":A1_43_0" type="internal" x="484.11" y="424.60" incLanes=":A1_5_0 B5A1_0 B5A1_1" intLanes=":A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_30_0 :A1_30_1 :A1_32_0 :A1_39_0 :A1_40_0"/>
    <junction id=":A1_44_0" type="internal" x="486.25" y="428.12" incLanes=":A1_6_0 B1A1_0 B3A1_1 B4A1_1 B5A1_0 B5A1_1 B6A1_0" intLanes=":A1_7_0 :A1_15_0 :A1_23_0 :A1_23_1 :A1_32_0 :A1_40_0"/>
    <junction id=":A1_45_0" type="internal" x="488.97" y="416.58" incLanes=":A1_11_0 B4A1_0 B4A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_30_0 :A1_30_1 :A1_36_0 :A1_37_0 :A1_37_1 :A1_39_0"/>
    <junction id=":A1_46_0" type="internal" x="489.77" y="416.58" incLanes=":A1_12_0 B4A1_0 B4A1_1" intLanes=":A1_4_0 :A1_5_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_29_0 :A1_30_0 :A1_30_1 :A1_37_0 :A1_37_1 :A1_39_0"/>
    <junction id=":A1_47_0" type="internal" x="493.89" y="416.49" incLanes=":A1_13_0 B2A1_1 B3A1_1 B4A1_0 B4A1_1 B5A1_0 B6A1_0" intLanes=":A1_5_0 :A1_14_0 :A1_22_0 :A1_30_0 :A1_30_1 :A1_39_0"/>
    <junction id=":A1_48_0" type="internal" x="485.26" y="408.37" incLanes=":A1_18_0 B3A1_0 B3A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_4_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_26_0 :A1_30_0 :A1_30_1 :A1_32_0 :A1_33_0 :A1_34_0 :A1_35_0 :A1_36_0 :A1_37_0 :A1_37_1"/>
    <junction id=":A1_49_0" type="internal" x="485.66" y="407.67" incLanes=":A1_19_0 B3A1_0 B3A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_11_0 :A1_12_0 :A1_22_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_36_0 :A1_37_0 :A1_37_1"/>
    <junction id=":A1_50_0" type="internal" x="487.64" y="404.07" incLanes=":A1_20_0 B1A1_1 B2A1_1 B3A1_0 B3A1_1 B4A1_0 B5A1_0" intLanes=":A1_4_0 :A1_12_0 :A1_21_0 :A1_29_0 :A1_37_0 :A1_37_1"/>
    <junction id=":A1_51_0" type="internal" x="476.29" y="407.47" incLanes=":A1_25_0 B2A1_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0 :A1_29_0 :A1_30_0 :A1_30_1 :A1_32_0 :A1_33_0 :A1_37_0 :A1_37_1 :A1_39_0 :A1_40_0 :A1_41_0"/>
    <junction id=":A1_52_0" type="internal" x="475.89" y="406.78" incLanes=":A1_26_0 B2A1_0 B2A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_18_0 :A1_19_0 :A1_29_0 :A1_30_0 :A1_30_1 :A1_32_0 :A1_33_0 :A1_34_0 :A1_35_0 :A1_36_0"/>
    <junction id=":A1_53_0" type="internal" x="473.75" y="403.27" incLanes=":A1_27_0 B1A1_1 B2A1_0 B2A1_1 B3A1_0 B4A1_0 B6A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_11_0 :A1_19_0 :A1_28_0 :A1_36_0"/>
    <junction id=":A1_54_0" type="internal" x="471.03" y="414.80" incLanes=":A1_32_0 B1A1_0 B1A1_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_15_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_26_0 :A1_36_0 :A1_37_0 :A1_37_1 :A1_39_0 :A1_40_0"/>
    <junction id=":A1_55_0" type="internal" x="470.23" y="414.80" incLanes=":A1_33_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_16_0 :A1_16_1 :A1_18_0 :A1_25_0 :A1_26_0 :A1_36_0 :A1_37_0 :A1_37_1 :A1_39_0 :A1_40_0 :A1_41_0"/>
    <junction id=":A1_56_0" type="internal" x="466.11" y="414.89" incLanes=":A1_34_0 B1A1_0 B1A1_1 B2A1_0 B3A1_0 B5A1_1 B6A1_1" intLanes=":A1_1_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_26_0 :A1_35_0"/>
    <junction id=":A1_57_0" type="internal" x="474.74" y="423.01" incLanes=":A1_39_0 B6A1_0 B6A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_22_0 :A1_23_0 :A1_23_1 :A1_25_0 :A1_30_0 :A1_30_1 :A1_32_0 :A1_33_0"/>
    <junction id=":A1_58_0" type="internal" x="474.34" y="423.71" incLanes=":A1_40_0 B6A1_0 B6A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_23_0 :A1_23_1 :A1_25_0 :A1_32_0 :A1_33_0"/>
    <junction id=":A1_59_0" type="internal" x="472.36" y="427.32" incLanes=":A1_41_0 B1A1_0 B2A1_0 B4A1_1 B5A1_1 B6A1_0 B6A1_1" intLanes=":A1_0_0 :A1_8_0 :A1_16_0 :A1_16_1 :A1_25_0 :A1_33_0"/>
    <junction id=":B1_19_0" type="internal" x="604.16" y="416.57" incLanes=":B1_3_0 A1B1_0 A1B1_1" intLanes=":B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_15_0 :B1_15_1 :B1_17_0"/>
    <junction id=":B1_20_0" type="internal" x="606.50" y="416.49" incLanes=":B1_4_0 A1B1_0 A1B1_1 B2B1_1 B6B1_0" intLanes=":B1_5_0 :B1_10_0 :B1_10_1 :B1_17_0"/>
    <junction id=":B1_21_0" type="internal" x="596.44" y="410.25" incLanes=":B1_7_0 B2B1_0 B2B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_13_0 :B1_14_0 :B1_15_0 :B1_15_1"/>
    <junction id=":B1_22_0" type="internal" x="593.75" y="403.27" incLanes=":B1_8_0 A1B1_0 B2B1_0 B2B1_1 C1B1_1" intLanes=":B1_3_0 :B1_9_0 :B1_15_0 :B1_15_1"/>
    <junction id=":B1_23_0" type="internal" x="590.23" y="414.80" incLanes=":B1_12_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_7_0 :B1_15_0 :B1_15_1 :B1_17_0 :B1_18_0"/>
    <junction id=":B1_24_0" type="internal" x="586.11" y="414.89" incLanes=":B1_13_0 B2B1_0 B6B1_1 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_14_0"/>
    <junction id=":B1_25_0" type="internal" x="593.23" y="424.71" incLanes=":B1_17_0 B6B1_0 B6B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_10_0 :B1_10_1 :B1_12_0"/>
    <junction id=":B1_26_0" type="internal" x="592.26" y="427.37" incLanes=":B1_18_0 A1B1_1 B6B1_1 C1B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_12_0"/>
    <junction id=":B2_18_0" type="internal" x="541.31" y="523.66" incLanes=":B2_3_0 A1B2_0 A1B2_1" intLanes=":B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_10_1 :B2_15_0 :B2_16_0"/>
    <junction id=":B2_19_0" type="internal" x="542.55" y="525.64" incLanes=":B2_4_0 A1B2_0 A1B2_1 B1B2_0 B3B2_1" intLanes=":B2_5_0 :B2_10_0 :B2_10_1 :B2_16_0"/>
    <junction id=":B2_20_0" type="internal" x="540.00" y="515.09" incLanes=":B2_7_0 B3B2_0" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_10_0 :B2_10_1 :B2_12_0 :B2_13_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B2_21_0" type="internal" x="547.64" y="507.99" incLanes=":B2_8_0 A1B2_0 B3B2_0 C2B2_1" intLanes=":B2_3_0 :B2_9_0 :B2_15_0"/>
    <junction id=":B2_22_0" type="internal" x="535.89" y="510.71" incLanes=":B2_12_0 C2B2_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_7_0 :B2_15_0 :B2_16_0 :B2_17_0"/>
    <junction id=":B2_23_0" type="internal" x="533.75" y="507.19" incLanes=":B2_13_0 B1B2_1 B3B2_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_14_0"/>
    <junction id=":B2_24_0" type="internal" x="528.80" y="518.27" incLanes=":B2_16_0 B1B2_0 B1B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_10_0 :B2_10_1 :B2_12_0"/>
    <junction id=":B2_25_0" type="internal" x="526.02" y="518.75" incLanes=":B2_17_0 A1B2_1 B1B2_1 C2B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_12_0"/>
    <junction id=":B3_18_0" type="internal" x="423.92" y="517.35" incLanes=":B3_2_0 B4B3_0" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_14_0 :B3_14_1 :B3_16_0"/>
    <junction id=":B3_19_0" type="internal" x="433.88" y="520.42" incLanes=":B3_3_0 A1B3_0 B4B3_0 C3B3_1" intLanes=":B3_4_0 :B3_10_0 :B3_16_0"/>
    <junction id=":B3_20_0" type="internal" x="425.66" y="511.60" incLanes=":B3_7_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0 :B3_14_0 :B3_14_1"/>
    <junction id=":B3_21_0" type="internal" x="427.64" y="507.99" incLanes=":B3_8_0 B2B3_1 B4B3_0 C3B3_0 C3B3_1" intLanes=":B3_2_0 :B3_9_0 :B3_14_0 :B3_14_1"/>
    <junction id=":B3_22_0" type="internal" x="415.57" y="509.24" incLanes=":B3_11_0 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_14_0 :B3_14_1 :B3_16_0 :B3_17_0"/>
    <junction id=":B3_23_0" type="internal" x="413.76" y="507.08" incLanes=":B3_12_0 A1B3_1 B2B3_1 C3B3_0" intLanes=":B3_1_0 :B3_7_0 :B3_13_0"/>
    <junction id=":B3_24_0" type="internal" x="417.16" y="522.78" incLanes=":B3_16_0 A1B3_0 A1B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_25_0" type="internal" x="416.06" y="524.84" incLanes=":B3_17_0 A1B3_0 A1B3_1 B2B3_0 B4B3_1" intLanes=":B3_0_0 :B3_5_0 :B3_5_1 :B3_11_0"/>
    <junction id=":B4_20_0" type="internal" x="363.56" y="421.13" incLanes=":B4_3_0 B5B4_0 B5B4_1" intLanes=":B4_6_0 :B4_6_1 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_16_0 :B4_16_1 :B4_18_0"/>
    <junction id=":B4_21_0" type="internal" x="366.25" y="428.11" incLanes=":B4_4_0 A1B4_0 B5B4_0 B5B4_1 C4B4_1" intLanes=":B4_5_0 :B4_11_0 :B4_11_1 :B4_18_0"/>
    <junction id=":B4_22_0" type="internal" x="369.77" y="416.58" incLanes=":B4_8_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_11_0 :B4_11_1 :B4_13_0 :B4_14_0 :B4_15_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_23_0" type="internal" x="373.89" y="416.49" incLanes=":B4_9_0 B3B4_1 B5B4_0 C4B4_0 C4B4_1" intLanes=":B4_3_0 :B4_10_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_24_0" type="internal" x="366.77" y="406.67" incLanes=":B4_13_0 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_6_0 :B4_6_1 :B4_8_0 :B4_16_0 :B4_16_1 :B4_18_0 :B4_19_0"/>
    <junction id=":B4_25_0" type="internal" x="367.74" y="404.01" incLanes=":B4_14_0 A1B4_1 B3B4_0 B3B4_1 C4B4_0" intLanes=":B4_1_0 :B4_1_1 :B4_8_0 :B4_15_0"/>
    <junction id=":B4_26_0" type="internal" x="355.84" y="414.81" incLanes=":B4_18_0 A1B4_0 A1B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_27_0" type="internal" x="353.50" y="414.89" incLanes=":B4_19_0 A1B4_0 A1B4_1 B3B4_0 B5B4_1" intLanes=":B4_0_0 :B4_6_0 :B4_6_1 :B4_13_0"/>
    <junction id=":B5_20_0" type="internal" x="424.11" y="320.68" incLanes=":B5_3_0 C5B5_0 C5B5_1" intLanes=":B5_6_0 :B5_6_1 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_16_0 :B5_16_1 :B5_18_0"/>
    <junction id=":B5_21_0" type="internal" x="426.25" y="324.19" incLanes=":B5_4_0 B4B5_1 B6B5_0 C5B5_0 C5B5_1" intLanes=":B5_5_0 :B5_11_0 :B5_11_1 :B5_18_0"/>
    <junction id=":B5_22_0" type="internal" x="431.20" y="313.12" incLanes=":B5_8_0 B4B5_0 B4B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_11_0 :B5_11_1 :B5_13_0 :B5_14_0 :B5_15_0 :B5_16_0 :B5_16_1"/>
    <junction id=":B5_23_0" type="internal" x="433.98" y="312.64" incLanes=":B5_9_0 A1B5_1 B4B5_0 B4B5_1 C5B5_0" intLanes=":B5_3_0 :B5_10_0 :B5_16_0 :B5_16_1"/>
    <junction id=":B5_24_0" type="internal" x="418.69" y="307.73" incLanes=":B5_13_0 A1B5_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_6_0 :B5_6_1 :B5_8_0 :B5_16_0 :B5_16_1 :B5_18_0 :B5_19_0"/>
    <junction id=":B5_25_0" type="internal" x="417.45" y="305.75" incLanes=":B5_14_0 A1B5_0 A1B5_1 B4B5_0 B6B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_8_0 :B5_15_0"/>
    <junction id=":B5_26_0" type="internal" x="417.06" y="317.57" incLanes=":B5_18_0 B6B5_0 B6B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_6_1 :B5_11_0 :B5_11_1 :B5_13_0"/>
    <junction id=":B5_27_0" type="internal" x="412.36" y="323.39" incLanes=":B5_19_0 A1B5_0 B6B5_0 B6B5_1 C5B5_1" intLanes=":B5_0_0 :B5_6_0 :B5_6_1 :B5_13_0"/>
    <junction id=":B6_19_0" type="internal" x="544.43" y="322.14" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_6_0 :B6_6_1 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0 :B6_15_0 :B6_15_1 :B6_17_0"/>
    <junction id=":B6_20_0" type="internal" x="546.24" y="324.31" incLanes=":B6_4_0 A1B6_1 B5B6_1 C6B6_0" intLanes=":B6_5_0 :B6_11_0 :B6_17_0"/>
    <junction id=":B6_21_0" type="internal" x="542.84" y="308.61" incLanes=":B6_8_0 A1B6_0 A1B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_11_0 :B6_12_0 :B6_13_0 :B6_14_0 :B6_15_0 :B6_15_1"/>
    <junction id=":B6_22_0" type="internal" x="543.94" y="306.55" incLanes=":B6_9_0 A1B6_0 A1B6_1 B1B6_1 B5B6_0" intLanes=":B6_3_0 :B6_10_0 :B6_15_0 :B6_15_1"/>
    <junction id=":B6_23_0" type="internal" x="533.51" y="312.13" incLanes=":B6_12_0 B1B6_0 B1B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_6_0 :B6_6_1 :B6_8_0 :B6_15_0 :B6_15_1 :B6_17_0 :B6_18_0"/>
    <junction id=":B6_24_0" type="internal" x="526.11" y="310.97" incLanes=":B6_13_0 A1B6_0 B1B6_0 B1B6_1 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_8_0 :B6_14_0"/>
    <junction id=":B6_25_0" type="internal" x="534.34" y="319.79" incLanes=":B6_17_0 C6B6_0 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_6_0 :B6_6_1 :B6_11_0 :B6_12_0"/>
    <junction id=":B6_26_0" type="internal" x="532.36" y="323.39" incLanes=":B6_18_0 B1B6_0 B5B6_1 C6B6_0 C6B6_1" intLanes=":B6_0_0 :B6_6_0 :B6_6_1 :B6_12_0"/>
    <junction id=":C1_19_0" type="internal" x="724.16" y="416.57" incLanes=":C1_3_0 B1C1_0 B1C1_1" intLanes=":C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_10_1 :C1_15_0 :C1_15_1 :C1_17_0"/>
    <junction id=":C1_20_0" type="internal" x="726.50" y="416.49" incLanes=":C1_4_0 B1C1_0 B1C1_1 C2C1_1 C6C1_0" intLanes=":C1_5_0 :C1_10_0 :C1_10_1 :C1_17_0"/>
    <junction id=":C1_21_0" type="internal" x="716.44" y="410.25" incLanes=":C1_7_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_10_0 :C1_10_1 :C1_12_0 :C1_13_0 :C1_14_0 :C1_15_0 :C1_15_1"/>
    <junction id=":C1_22_0" type="internal" x="713.75" y="403.27" incLanes=":C1_8_0 B1C1_0 C2C1_0 C2C1_1 D1C1_1" intLanes=":C1_3_0 :C1_9_0 :C1_15_0 :C1_15_1"/>
    <junction id=":C1_23_0" type="internal" x="710.23" y="414.80" incLanes=":C1_12_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_7_0 :C1_15_0 :C1_15_1 :C1_17_0 :C1_18_0"/>
    <junction id=":C1_24_0" type="internal" x="706.11" y="414.89" incLanes=":C1_13_0 C2C1_0 C6C1_1 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_14_0"/>
    <junction id=":C1_25_0" type="internal" x="713.23" y="424.71" incLanes=":C1_17_0 C6C1_0 C6C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_10_0 :C1_10_1 :C1_12_0"/>
    <junction id=":C1_26_0" type="internal" x="712.26" y="427.37" incLanes=":C1_18_0 B1C1_1 C6C1_1 D1C1_0" intLanes=":C1_0_0 :C1_6_0 :C1_12_0"/>
    <junction id=":C2_18_0" type="internal" x="601.31" y="627.58" incLanes=":C2_3_0 B2C2_0 B2C2_1" intLanes=":C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_10_1 :C2_15_0 :C2_16_0"/>
    <junction id=":C2_19_0" type="internal" x="602.55" y="629.56" incLanes=":C2_4_0 B2C2_0 B2C2_1 C1C2_0 C3C2_1" intLanes=":C2_5_0 :C2_10_0 :C2_10_1 :C2_16_0"/>
    <junction id=":C2_20_0" type="internal" x="600.00" y="619.01" incLanes=":C2_7_0 C3C2_0" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_14_0 :C2_15_0"/>
    <junction id=":C2_21_0" type="internal" x="607.64" y="611.92" incLanes=":C2_8_0 B2C2_0 C3C2_0 D2C2_1" intLanes=":C2_3_0 :C2_9_0 :C2_15_0"/>
    <junction id=":C2_22_0" type="internal" x="595.89" y="614.63" incLanes=":C2_12_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_7_0 :C2_15_0 :C2_16_0 :C2_17_0"/>
    <junction id=":C2_23_0" type="internal" x="593.75" y="611.12" incLanes=":C2_13_0 C1C2_1 C3C2_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_7_0 :C2_14_0"/>
    <junction id=":C2_24_0" type="internal" x="588.80" y="622.19" incLanes=":C2_16_0 C1C2_0 C1C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_10_0 :C2_10_1 :C2_12_0"/>
    <junction id=":C2_25_0" type="internal" x="586.02" y="622.67" incLanes=":C2_17_0 B2C2_1 C1C2_1 D2C2_0" intLanes=":C2_0_0 :C2_6_0 :C2_12_0"/>
    <junction id=":C3_19_0" type="internal" x="366.49" y="623.18" incLanes=":C3_2_0 C4C3_0 C4C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_10_1 :C3_15_0 :C3_15_1 :C3_17_0"/>
    <junction id=":C3_20_0" type="internal" x="373.89" y="624.34" incLanes=":C3_3_0 B3C3_0 C4C3_0 C4C3_1 D3C3_1" intLanes=":C3_4_0 :C3_10_0 :C3_10_1 :C3_17_0"/>
    <junction id=":C3_21_0" type="internal" x="365.66" y="615.52" incLanes=":C3_7_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_10_0 :C3_10_1 :C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_15_1"/>
    <junction id=":C3_22_0" type="internal" x="367.64" y="611.92" incLanes=":C3_8_0 C2C3_1 C4C3_0 D3C3_0 D3C3_1" intLanes=":C3_2_0 :C3_9_0 :C3_15_0 :C3_15_1"/>
    <junction id=":C3_23_0" type="internal" x="355.57" y="613.17" incLanes=":C3_12_0 C2C3_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_15_0 :C3_15_1 :C3_17_0 :C3_18_0"/>
    <junction id=":C3_24_0" type="internal" x="353.76" y="611.00" incLanes=":C3_13_0 B3C3_1 C2C3_1 D3C3_0" intLanes=":C3_1_0 :C3_7_0 :C3_14_0"/>
    <junction id=":C3_25_0" type="internal" x="357.16" y="626.70" incLanes=":C3_17_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_10_0 :C3_10_1 :C3_12_0"/>
    <junction id=":C3_26_0" type="internal" x="356.06" y="628.76" incLanes=":C3_18_0 B3C3_0 B3C3_1 C2C3_0 C4C3_1" intLanes=":C3_0_0 :C3_5_0 :C3_5_1 :C3_12_0"/>
    <junction id=":C4_19_0" type="internal" x="243.56" y="421.13" incLanes=":C4_2_0 C5C4_0 C5C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_10_1 :C4_15_0 :C4_15_1 :C4_17_0"/>
    <junction id=":C4_20_0" type="internal" x="246.25" y="428.11" incLanes=":C4_3_0 B4C4_0 C5C4_0 C5C4_1 D4C4_1" intLanes=":C4_4_0 :C4_10_0 :C4_10_1 :C4_17_0"/>
    <junction id=":C4_21_0" type="internal" x="249.77" y="416.58" incLanes=":C4_7_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_10_0 :C4_10_1 :C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_15_1"/>
    <junction id=":C4_22_0" type="internal" x="253.89" y="416.49" incLanes=":C4_8_0 C3C4_1 C5C4_0 D4C4_0 D4C4_1" intLanes=":C4_2_0 :C4_9_0 :C4_15_0 :C4_15_1"/>
    <junction id=":C4_23_0" type="internal" x="246.77" y="406.67" incLanes=":C4_12_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_15_0 :C4_15_1 :C4_17_0 :C4_18_0"/>
    <junction id=":C4_24_0" type="internal" x="247.74" y="404.01" incLanes=":C4_13_0 B4C4_1 C3C4_1 D4C4_0" intLanes=":C4_1_0 :C4_7_0 :C4_14_0"/>
    <junction id=":C4_25_0" type="internal" x="235.84" y="414.81" incLanes=":C4_17_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_10_0 :C4_10_1 :C4_12_0"/>
    <junction id=":C4_26_0" type="internal" x="233.50" y="414.89" incLanes=":C4_18_0 B4C4_0 B4C4_1 C3C4_0 C5C4_1" intLanes=":C4_0_0 :C4_5_0 :C4_5_1 :C4_12_0"/>
    <junction id=":C5_19_0" type="internal" x="364.11" y="216.76" incLanes=":C5_3_0 D5C5_0 D5C5_1" intLanes=":C5_6_0 :C5_6_1 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_16_0 :C5_17_0"/>
    <junction id=":C5_20_0" type="internal" x="366.25" y="220.27" incLanes=":C5_4_0 C4C5_1 C6C5_0 D5C5_0 D5C5_1" intLanes=":C5_5_0 :C5_11_0 :C5_11_1 :C5_17_0"/>
    <junction id=":C5_21_0" type="internal" x="371.20" y="209.20" incLanes=":C5_8_0 C4C5_0 C4C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_11_0 :C5_11_1 :C5_13_0 :C5_14_0 :C5_15_0 :C5_16_0"/>
    <junction id=":C5_22_0" type="internal" x="373.98" y="208.72" incLanes=":C5_9_0 B5C5_1 C4C5_1 D5C5_0" intLanes=":C5_3_0 :C5_10_0 :C5_16_0"/>
    <junction id=":C5_23_0" type="internal" x="358.69" y="203.81" incLanes=":C5_13_0 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_6_0 :C5_6_1 :C5_8_0 :C5_16_0 :C5_17_0 :C5_18_0"/>
    <junction id=":C5_24_0" type="internal" x="357.45" y="201.82" incLanes=":C5_14_0 B5C5_0 B5C5_1 C4C5_0 C6C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_8_0 :C5_15_0"/>
    <junction id=":C5_25_0" type="internal" x="357.06" y="213.65" incLanes=":C5_17_0 C6C5_0 C6C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_6_1 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_26_0" type="internal" x="352.36" y="219.47" incLanes=":C5_18_0 B5C5_0 C6C5_0 C6C5_1 D5C5_1" intLanes=":C5_0_0 :C5_6_0 :C5_6_1 :C5_13_0"/>
    <junction id=":C6_20_0" type="internal" x="604.43" y="218.22" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_6_0 :C6_6_1 :C6_8_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_11_1 :C6_16_0 :C6_16_1 :C6_18_0"/>
    <junction id=":C6_21_0" type="internal" x="606.24" y="220.39" incLanes=":C6_4_0 B6C6_1 C5C6_0 C5C6_1 D6C6_0" intLanes=":C6_5_0 :C6_11_0 :C6_11_1 :C6_18_0"/>
    <junction id=":C6_22_0" type="internal" x="602.84" y="204.69" incLanes=":C6_8_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_11_0 :C6_11_1 :C6_13_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_16_1"/>
    <junction id=":C6_23_0" type="internal" x="603.94" y="202.62" incLanes=":C6_9_0 B6C6_0 B6C6_1 C1C6_1 C5C6_0" intLanes=":C6_3_0 :C6_10_0 :C6_16_0 :C6_16_1"/>
    <junction id=":C6_24_0" type="internal" x="593.51" y="208.21" incLanes=":C6_13_0 C1C6_0 C1C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_6_0 :C6_6_1 :C6_8_0 :C6_16_0 :C6_16_1 :C6_18_0 :C6_19_0"/>
    <junction id=":C6_25_0" type="internal" x="586.11" y="207.05" incLanes=":C6_14_0 B6C6_0 C1C6_0 C1C6_1 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_8_0 :C6_15_0"/>
    <junction id=":C6_26_0" type="internal" x="594.34" y="215.87" incLanes=":C6_18_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_6_0 :C6_6_1 :C6_11_0 :C6_11_1 :C6_13_0"/>
    <junction id=":C6_27_0" type="internal" x="592.36" y="219.47" incLanes=":C6_19_0 C1C6_0 C5C6_1 D6C6_0 D6C6_1" intLanes=":C6_0_0 :C6_6_0 :C6_6_1 :C6_13_0"/>
    <junction id=":D1_19_0" type="internal" x="844.16" y="416.57" incLanes=":D1_3_0 C1D1_0 C1D1_1" intLanes=":D1_6_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_10_1 :D1_15_0 :D1_15_1 :D1_17_0"/>
    <junction id=":D1_20_0" type="internal" x="846.50" y="416.49" incLanes=":D1_4_0 C1D1_0 C1D1_1 D2D1_1 D6D1_0" intLanes=":D1_5_0 :D1_10_0 :D1_10_1 :D1_17_0"/>
    <junction id=":D1_21_0" type="internal" x="836.44" y="410.25" incLanes=":D1_7_0 D2D1_0 D2D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_10_0 :D1_10_1 :D1_12_0 :D1_13_0 :D1_14_0 :D1_15_0 :D1_15_1"/>
    <junction id=":D1_22_0" type="internal" x="833.75" y="403.27" incLanes=":D1_8_0 C1D1_0 D2D1_0 D2D1_1 E1D1_1" intLanes=":D1_3_0 :D1_9_0 :D1_15_0 :D1_15_1"/>
    <junction id=":D1_23_0" type="internal" x="830.23" y="414.80" incLanes=":D1_12_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_6_0 :D1_7_0 :D1_15_0 :D1_15_1 :D1_17_0 :D1_18_0"/>
    <junction id=":D1_24_0" type="internal" x="826.11" y="414.89" incLanes=":D1_13_0 D2D1_0 D6D1_1 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_7_0 :D1_14_0"/>
    <junction id=":D1_25_0" type="internal" x="833.23" y="424.71" incLanes=":D1_17_0 D6D1_0 D6D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_10_0 :D1_10_1 :D1_12_0"/>
    <junction id=":D1_26_0" type="internal" x="832.26" y="427.37" incLanes=":D1_18_0 C1D1_1 D6D1_1 E1D1_0" intLanes=":D1_0_0 :D1_6_0 :D1_12_0"/>
    <junction id=":D2_19_0" type="internal" x="661.31" y="731.50" incLanes=":D2_3_0 C2D2_0 C2D2_1" intLanes=":D2_6_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_10_1 :D2_15_0 :D2_15_1 :D2_17_0"/>
    <junction id=":D2_20_0" type="internal" x="662.55" y="733.48" incLanes=":D2_4_0 C2D2_0 C2D2_1 D1D2_0 D3D2_1" intLanes=":D2_5_0 :D2_10_0 :D2_10_1 :D2_17_0"/>
    <junction id=":D2_21_0" type="internal" x="662.94" y="721.66" incLanes=":D2_7_0 D3D2_0 D3D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_10_0 :D2_10_1 :D2_12_0 :D2_13_0 :D2_14_0 :D2_15_0 :D2_15_1"/>
    <junction id=":D2_22_0" type="internal" x="667.64" y="715.84" incLanes=":D2_8_0 C2D2_0 D3D2_0 D3D2_1 E2D2_1" intLanes=":D2_3_0 :D2_9_0 :D2_15_0 :D2_15_1"/>
    <junction id=":D2_23_0" type="internal" x="655.89" y="718.55" incLanes=":D2_12_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_6_0 :D2_7_0 :D2_15_0 :D2_15_1 :D2_17_0 :D2_18_0"/>
    <junction id=":D2_24_0" type="internal" x="653.75" y="715.04" incLanes=":D2_13_0 D1D2_1 D3D2_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_7_0 :D2_14_0"/>
    <junction id=":D2_25_0" type="internal" x="648.80" y="726.11" incLanes=":D2_17_0 D1D2_0 D1D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_10_0 :D2_10_1 :D2_12_0"/>
    <junction id=":D2_26_0" type="internal" x="646.02" y="726.59" incLanes=":D2_18_0 C2D2_1 D1D2_1 E2D2_0" intLanes=":D2_0_0 :D2_6_0 :D2_12_0"/>
    <junction id=":D3_19_0" type="internal" x="306.49" y="727.10" incLanes=":D3_2_0 D4D3_0 D4D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_10_1 :D3_15_0 :D3_15_1 :D3_17_0"/>
    <junction id=":D3_20_0" type="internal" x="313.89" y="728.26" incLanes=":D3_3_0 C3D3_0 D4D3_0 D4D3_1 E3D3_1" intLanes=":D3_4_0 :D3_10_0 :D3_10_1 :D3_17_0"/>
    <junction id=":D3_21_0" type="internal" x="305.66" y="719.44" incLanes=":D3_7_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_10_0 :D3_10_1 :D3_12_0 :D3_13_0 :D3_14_0 :D3_15_0 :D3_15_1"/>
    <junction id=":D3_22_0" type="internal" x="307.64" y="715.84" incLanes=":D3_8_0 D2D3_1 D4D3_0 E3D3_0 E3D3_1" intLanes=":D3_2_0 :D3_9_0 :D3_15_0 :D3_15_1"/>
    <junction id=":D3_23_0" type="internal" x="295.57" y="717.09" incLanes=":D3_12_0 D2D3_0 D2D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_5_0 :D3_5_1 :D3_7_0 :D3_15_0 :D3_15_1 :D3_17_0 :D3_18_0"/>
    <junction id=":D3_24_0" type="internal" x="293.76" y="714.92" incLanes=":D3_13_0 C3D3_1 D2D3_1 E3D3_0" intLanes=":D3_1_0 :D3_7_0 :D3_14_0"/>
    <junction id=":D3_25_0" type="internal" x="297.16" y="730.62" incLanes=":D3_17_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_10_0 :D3_10_1 :D3_12_0"/>
    <junction id=":D3_26_0" type="internal" x="296.06" y="732.68" incLanes=":D3_18_0 C3D3_0 C3D3_1 D2D3_0 D4D3_1" intLanes=":D3_0_0 :D3_5_0 :D3_5_1 :D3_12_0"/>
    <junction id=":D4_19_0" type="internal" x="123.56" y="421.13" incLanes=":D4_2_0 D5D4_0 D5D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0 :D4_10_1 :D4_15_0 :D4_15_1 :D4_17_0"/>
    <junction id=":D4_20_0" type="internal" x="126.25" y="428.11" incLanes=":D4_3_0 C4D4_0 D5D4_0 D5D4_1 E4D4_1" intLanes=":D4_4_0 :D4_10_0 :D4_10_1 :D4_17_0"/>
    <junction id=":D4_21_0" type="internal" x="129.77" y="416.58" incLanes=":D4_7_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_10_0 :D4_10_1 :D4_12_0 :D4_13_0 :D4_14_0 :D4_15_0 :D4_15_1"/>
    <junction id=":D4_22_0" type="internal" x="133.89" y="416.49" incLanes=":D4_8_0 D3D4_1 D5D4_0 E4D4_0 E4D4_1" intLanes=":D4_2_0 :D4_9_0 :D4_15_0 :D4_15_1"/>
    <junction id=":D4_23_0" type="internal" x="126.77" y="406.67" incLanes=":D4_12_0 D3D4_0 D3D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_5_0 :D4_5_1 :D4_7_0 :D4_15_0 :D4_15_1 :D4_17_0 :D4_18_0"/>
    <junction id=":D4_24_0" type="internal" x="127.74" y="404.01" incLanes=":D4_13_0 C4D4_1 D3D4_1 E4D4_0" intLanes=":D4_1_0 :D4_7_0 :D4_14_0"/>
    <junction id=":D4_25_0" type="internal" x="115.84" y="414.81" incLanes=":D4_17_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_10_0 :D4_10_1 :D4_12_0"/>
    <junction id=":D4_26_0" type="internal" x="113.50" y="414.89" incLanes=":D4_18_0 C4D4_0 C4D4_1 D3D4_0 D5D4_1" intLanes=":D4_0_0 :D4_5_0 :D4_5_1 :D4_12_0"/>
    <junction id=":D5_19_0" type="internal" x="304.11" y="112.83" incLanes=":D5_3_0 E5D5_0 E5D5_1" intLanes=":D5_6_0 :D5_6_1 :D5_8_0 :D5_9_0 :D5_10_0 :D5_11_0 :D5_11_1 :D5_16_0 :D5_17_0"/>
    <junction id=":D5_20_0" type="internal" x="306.25" y="116.35" incLanes=":D5_4_0 D4D5_1 D6D5_0 E5D5_0 E5D5_1" intLanes=":D5_5_0 :D5_11_0 :D5_11_1 :D5_17_0"/>
    <junction id=":D5_21_0" type="internal" x="311.20" y="105.27" incLanes=":D5_8_0 D4D5_0 D4D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_11_0 :D5_11_1 :D5_13_0 :D5_14_0 :D5_15_0 :D5_16_0"/>
    <junction id=":D5_22_0" type="internal" x="313.98" y="104.79" incLanes=":D5_9_0 C5D5_1 D4D5_1 E5D5_0" intLanes=":D5_3_0 :D5_10_0 :D5_16_0"/>
    <junction id=":D5_23_0" type="internal" x="298.69" y="99.88" incLanes=":D5_13_0 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_6_0 :D5_6_1 :D5_8_0 :D5_16_0 :D5_17_0 :D5_18_0"/>
    <junction id=":D5_24_0" type="internal" x="297.45" y="97.90" incLanes=":D5_14_0 C5D5_0 C5D5_1 D4D5_0 D6D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_8_0 :D5_15_0"/>
    <junction id=":D5_25_0" type="internal" x="297.06" y="109.72" incLanes=":D5_17_0 D6D5_0 D6D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_6_1 :D5_11_0 :D5_11_1 :D5_13_0"/>
    <junction id=":D5_26_0" type="internal" x="292.36" y="115.55" incLanes=":D5_18_0 C5D5_0 D6D5_0 D6D5_1 E5D5_1" intLanes=":D5_0_0 :D5_6_0 :D5_6_1 :D5_13_0"/>
    <junction id=":D6_19_0" type="internal" x="664.43" y="114.29" incLanes=":D6_3_0 D5D6_0 D5D6_1" intLanes=":D6_6_0 :D6_6_1 :D6_8_0 :D6_9_0 :D6_10_0 :D6_11_0 :D6_15_0 :D6_15_1 :D6_17_0"/>
    <junction id=":D6_20_0" type="internal" x="666.24" y="116.46" incLanes=":D6_4_0 C6D6_1 D5D6_1 E6D6_0" intLanes=":D6_5_0 :D6_11_0 :D6_17_0"/>
    <junction id=":D6_21_0" type="internal" x="662.84" y="100.76" incLanes=":D6_8_0 C6D6_0 C6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_11_0 :D6_12_0 :D6_13_0 :D6_14_0 :D6_15_0 :D6_15_1"/>
    <junction id=":D6_22_0" type="internal" x="663.94" y="98.70" incLanes=":D6_9_0 C6D6_0 C6D6_1 D1D6_1 D5D6_0" intLanes=":D6_3_0 :D6_10_0 :D6_15_0 :D6_15_1"/>
    <junction id=":D6_23_0" type="internal" x="653.51" y="104.28" incLanes=":D6_12_0 D1D6_0 D1D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_6_0 :D6_6_1 :D6_8_0 :D6_15_0 :D6_15_1 :D6_17_0 :D6_18_0"/>
    <junction id=":D6_24_0" type="internal" x="646.12" y="103.12" incLanes=":D6_13_0 C6D6_0 D1D6_0 D1D6_1 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_8_0 :D6_14_0"/>
    <junction id=":D6_25_0" type="internal" x="654.34" y="111.94" incLanes=":D6_17_0 E6D6_0 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_6_0 :D6_6_1 :D6_11_0 :D6_12_0"/>
    <junction id=":D6_26_0" type="internal" x="652.36" y="115.55" incLanes=":D6_18_0 D1D6_0 D5D6_1 E6D6_0 E6D6_1" intLanes=":D6_0_0 :D6_6_0 :D6_6_1 :D6_12_0"/>
    <junction id=":E1_12_0" type="internal" x="956.44" y="410.25" incLanes=":E1_2_0 E2E1_0 E2E1_1" intLanes=":E1_6_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1"/>
    <junction id=":E1_13_0" type="internal" x="953.75" y="403.27" incLanes=":E1_3_0 D1E1_0 D1E1_1 E2E1_0 E2E1_1" intLanes=":E1_4_0 :E1_4_1 :E1_9_0 :E1_9_1"/>
    <junction id=":E1_14_0" type="internal" x="946.51" y="415.69" incLanes=":E1_7_0 E2E1_0 E6E1_1" intLanes=":E1_2_0 :E1_8_0"/>
    <junction id=":E1_15_0" type="internal" x="952.26" y="427.37" incLanes=":E1_11_0 D1E1_1 E6E1_0 E6E1_1" intLanes=":E1_0_0 :E1_0_1 :E1_6_0"/>
    <junction id=":E2_12_0" type="internal" x="722.94" y="825.58" incLanes=":E2_2_0 E3E2_0 E3E2_1" intLanes=":E2_6_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1"/>
    <junction id=":E2_13_0" type="internal" x="727.64" y="819.76" incLanes=":E2_3_0 D2E2_0 D2E2_1 E3E2_0 E3E2_1" intLanes=":E2_4_0 :E2_4_1 :E2_9_0 :E2_9_1"/>
    <junction id=":E2_14_0" type="internal" x="713.26" y="819.70" incLanes=":E2_7_0 E1E2_1 E3E2_0" intLanes=":E2_2_0 :E2_8_0"/>
    <junction id=":E2_15_0" type="internal" x="706.02" y="830.51" incLanes=":E2_11_0 D2E2_1 E1E2_0 E1E2_1" intLanes=":E2_0_0 :E2_0_1 :E2_6_0"/>
    <junction id=":E3_11_0" type="internal" x="246.49" y="831.02" incLanes=":E3_2_0 E4E3_0 E4E3_1" intLanes=":E3_5_0 :E3_6_0 :E3_7_0 :E3_8_0 :E3_8_1"/>
    <junction id=":E3_12_0" type="internal" x="253.89" y="832.18" incLanes=":E3_3_0 D3E3_0 E4E3_0 E4E3_1" intLanes=":E3_4_0 :E3_8_0 :E3_8_1"/>
    <junction id=":E3_13_0" type="internal" x="246.74" y="819.70" incLanes=":E3_6_0 E2E3_1 E4E3_0" intLanes=":E3_2_0 :E3_7_0"/>
    <junction id=":E3_14_0" type="internal" x="233.76" y="818.84" incLanes=":E3_10_0 D3E3_1 E2E3_0 E2E3_1" intLanes=":E3_0_0 :E3_0_1 :E3_5_0"/>
    <junction id=":E4_12_0" type="internal" x="3.56" y="421.13" incLanes=":E4_2_0 E5E4_0 E5E4_1" intLanes=":E4_6_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1"/>
    <junction id=":E4_13_0" type="internal" x="6.25" y="428.11" incLanes=":E4_3_0 D4E4_0 D4E4_1 E5E4_0 E5E4_1" intLanes=":E4_4_0 :E4_4_1 :E4_9_0 :E4_9_1"/>
    <junction id=":E4_14_0" type="internal" x="13.49" y="415.69" incLanes=":E4_7_0 E3E4_1 E5E4_0" intLanes=":E4_2_0 :E4_8_0"/>
    <junction id=":E4_15_0" type="internal" x="7.74" y="404.01" incLanes=":E4_11_0 D4E4_1 E3E4_0 E3E4_1" intLanes=":E4_0_0 :E4_0_1 :E4_6_0"/>
    <junction id=":E5_12_0" type="internal" x="246.74" y="11.68" incLanes=":E5_3_0 E4E5_1 E6E5_0" intLanes=":E5_4_0 :E5_10_0"/>
    <junction id=":E5_13_0" type="internal" x="253.98" y="0.87" incLanes=":E5_7_0 D5E5_1 E4E5_0 E4E5_1" intLanes=":E5_2_0 :E5_8_0 :E5_8_1"/>
    <junction id=":E5_14_0" type="internal" x="237.06" y="5.80" incLanes=":E5_10_0 E6E5_0 E6E5_1" intLanes=":E5_2_0 :E5_3_0 :E5_4_0 :E5_5_0 :E5_5_1"/>
    <junction id=":E5_15_0" type="internal" x="232.36" y="11.62" incLanes=":E5_11_0 D5E5_0 D5E5_1 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_5_0 :E5_5_1"/>
    <junction id=":E6_11_0" type="internal" x="726.24" y="12.54" incLanes=":E6_3_0 D6E6_1 E5E6_0 E5E6_1" intLanes=":E6_4_0 :E6_4_1 :E6_9_0"/>
    <junction id=":E6_12_0" type="internal" x="713.51" y="0.36" incLanes=":E6_6_0 E1E6_0 E1E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_9_0 :E6_10_0"/>
    <junction id=":E6_13_0" type="internal" x="706.11" y="-0.80" incLanes=":E6_7_0 D6E6_0 E1E6_0 E1E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_8_0"/>
    <junction id=":E6_14_0" type="internal" x="713.26" y="11.68" incLanes=":E6_10_0 E1E6_0 E5E6_1" intLanes=":E6_0_0 :E6_6_0"/>

    <connection from="A1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_1" tl="B1" linkIndex="11" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="l" state="o"/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="t" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_1" tl="B2" linkIndex="11" dir="s" state="O"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="l" state="o"/>
    <connection from="A1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="t" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="O"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="A1B3" to="B3A1" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="t" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="s" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="s" state="O"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B4" to="B4A1" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="t" state="o"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="A1B5" to="B5B6" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="A1B5" to="B5A1" fromLane="1" toLane="1" via=":B5_4_0" tl="B5" linkIndex="4" dir="t" state="o"/>
    <connection from="A1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_14_0" tl="B6" linkIndex="14" dir="r" state="O"/>
    <connection from="A1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_15_0" tl="B6" linkIndex="15" dir="s" state="O"/>
    <connection from="A1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_15_1" tl="B6" linkIndex="16" dir="s" state="O"/>
    <connection from="A1B6" to="B6B1" fromLane="1" toLane="1" via=":B6_17_0" tl="B6" linkIndex="17" dir="l" state="o"/>
    <connection from="A1B6" to="B6A1" fromLane="1" toLane="1" via=":B6_18_0" tl="B6" linkIndex="18" dir="t" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="R" state="O"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="L" state="o"/>
    <connection from="B1A1" to="A1B6" fromLane="1" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="l" state="o"/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="t" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="t" state="o"/>
    <connection from="B1B6" to="B6A1" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="R" state="o"/>
    <connection from="B1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B6" to="B6B1" fromLane="1" toLane="1" via=":B6_4_0" tl="B6" linkIndex="4" dir="t" state="o"/>
    <connection from="B1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_10_1" tl="C1" linkIndex="11" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="l" state="o"/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="t" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_1" tl="A1" linkIndex="3" dir="s" state="o"/>
    <connection from="B2A1" to="A1B6" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="L" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B2A1" to="A1B2" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="t" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" tl="B1" linkIndex="14" dir="r" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="R" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="1" toLane="1" via=":B1_15_1" tl="B1" linkIndex="16" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_17_0" tl="B1" linkIndex="17" dir="l" state="o"/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" tl="B1" linkIndex="18" dir="t" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="t" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_10_1" tl="C2" linkIndex="11" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="l" state="o"/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="t" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_35_0" tl="A1" linkIndex="35" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_36_0" tl="A1" linkIndex="36" dir="R" state="o"/>
    <connection from="B3A1" to="A1B6" fromLane="0" toLane="0" via=":A1_37_0" tl="A1" linkIndex="37" dir="s" state="o"/>
    <connection from="B3A1" to="A1B6" fromLane="1" toLane="1" via=":A1_37_1" tl="A1" linkIndex="38" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_39_0" tl="A1" linkIndex="39" dir="L" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_40_0" tl="A1" linkIndex="40" dir="l" state="o"/>
    <connection from="B3A1" to="A1B3" fromLane="1" toLane="1" via=":A1_41_0" tl="A1" linkIndex="41" dir="t" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_14_0" tl="B2" linkIndex="14" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_0" tl="B2" linkIndex="16" dir="l" state="o"/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1" via=":B2_17_0" tl="B2" linkIndex="17" dir="t" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="L" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="L" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4B3" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="t" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="t" state="o"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_28_0" tl="A1" linkIndex="28" dir="r" state="O"/>
    <connection from="B4A1" to="A1B6" fromLane="0" toLane="0" via=":A1_29_0" tl="A1" linkIndex="29" dir="R" state="O"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_30_0" tl="A1" linkIndex="30" dir="s" state="O"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_30_1" tl="A1" linkIndex="31" dir="s" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_32_0" tl="A1" linkIndex="32" dir="L" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_33_0" tl="A1" linkIndex="33" dir="l" state="o"/>
    <connection from="B4A1" to="A1B4" fromLane="1" toLane="1" via=":A1_34_0" tl="A1" linkIndex="34" dir="t" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4B3" to="B3B4" fromLane="1" toLane="1" via=":B3_12_0" tl="B3" linkIndex="12" dir="t" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_15_0" tl="B5" linkIndex="15" dir="r" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_16_0" tl="B5" linkIndex="16" dir="L" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_16_1" tl="B5" linkIndex="17" dir="L" state="o"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_18_0" tl="B5" linkIndex="18" dir="l" state="o"/>
    <connection from="B4B5" to="B5B4" fromLane="1" toLane="1" via=":B5_19_0" tl="B5" linkIndex="19" dir="t" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="O"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="B4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="t" state="o"/>
    <connection from="B5A1" to="A1B6" fromLane="0" toLane="0" via=":A1_21_0" tl="A1" linkIndex="21" dir="r" state="o"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_22_0" tl="A1" linkIndex="22" dir="R" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="s" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_23_1" tl="A1" linkIndex="24" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_25_0" tl="A1" linkIndex="25" dir="L" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_26_0" tl="A1" linkIndex="26" dir="l" state="o"/>
    <connection from="B5A1" to="A1B5" fromLane="1" toLane="1" via=":A1_27_0" tl="A1" linkIndex="27" dir="t" state="o"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="R" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_11_1" tl="B4" linkIndex="12" dir="R" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="B5B4" to="B4B5" fromLane="1" toLane="1" via=":B4_14_0" tl="B4" linkIndex="14" dir="t" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_10_0" tl="B6" linkIndex="10" dir="r" state="o"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_11_0" tl="B6" linkIndex="11" dir="L" state="o"/>
    <connection from="B5B6" to="B6A1" fromLane="1" toLane="1" via=":B6_12_0" tl="B6" linkIndex="12" dir="l" state="o"/>
    <connection from="B5B6" to="B6B5" fromLane="1" toLane="1" via=":B6_13_0" tl="B6" linkIndex="13" dir="t" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="B5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_4_0" tl="C5" linkIndex="4" dir="t" state="o"/>
    <connection from="B6A1" to="A1B1" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="r" state="o"/>
    <connection from="B6A1" to="A1B2" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="R" state="o"/>
    <connection from="B6A1" to="A1B3" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="s" state="o"/>
    <connection from="B6A1" to="A1B3" fromLane="1" toLane="1" via=":A1_16_1" tl="A1" linkIndex="17" dir="s" state="o"/>
    <connection from="B6A1" to="A1B4" fromLane="1" toLane="1" via=":A1_18_0" tl="A1" linkIndex="18" dir="L" state="o"/>
    <connection from="B6A1" to="A1B5" fromLane="1" toLane="1" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B6A1" to="A1B6" fromLane="1" toLane="1" via=":A1_20_0" tl="A1" linkIndex="20" dir="t" state="o"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="L" state="o"/>
    <connection from="B6B1" to="B1A1" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="B6B1" to="B1B6" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="t" state="o"/>
    <connection from="B6B5" to="B5A1" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="r" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="R" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_6_1" tl="B5" linkIndex="7" dir="R" state="o"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="B6B5" to="B5B6" fromLane="1" toLane="1" via=":B5_9_0" tl="B5" linkIndex="9" dir="t" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_15_0" tl="C6" linkIndex="15" dir="r" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_16_0" tl="C6" linkIndex="16" dir="s" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_16_1" tl="C6" linkIndex="17" dir="s" state="O"/>
    <connection from="B6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_18_0" tl="C6" linkIndex="18" dir="l" state="o"/>
    <connection from="B6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_19_0" tl="C6" linkIndex="19" dir="t" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="t" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="t" state="o"/>
    <connection from="C1C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="R" state="o"/>
    <connection from="C1C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C6" to="C6C1" fromLane="1" toLane="1" via=":C6_4_0" tl="C6" linkIndex="4" dir="t" state="o"/>
    <connection from="C1D1" to="D1D6" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="O"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_10_1" tl="D1" linkIndex="11" dir="s" state="O"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_12_0" tl="D1" linkIndex="12" dir="l" state="o"/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="t" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="t" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" tl="C1" linkIndex="14" dir="r" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="R" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_15_1" tl="C1" linkIndex="16" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_17_0" tl="C1" linkIndex="17" dir="l" state="o"/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1" via=":C1_18_0" tl="C1" linkIndex="18" dir="t" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="t" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_10_1" tl="D2" linkIndex="11" dir="s" state="O"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_12_0" tl="D2" linkIndex="12" dir="l" state="o"/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="t" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="r" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_14_0" tl="B3" linkIndex="14" dir="s" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_14_1" tl="B3" linkIndex="15" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_16_0" tl="B3" linkIndex="16" dir="l" state="o"/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_17_0" tl="B3" linkIndex="17" dir="t" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" tl="C2" linkIndex="14" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_16_0" tl="C2" linkIndex="16" dir="l" state="o"/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1" via=":C2_17_0" tl="C2" linkIndex="17" dir="t" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C4" to="C4C3" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="t" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="O"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="O"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="O"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="t" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_15_0" tl="B4" linkIndex="15" dir="r" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_16_0" tl="B4" linkIndex="16" dir="s" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_16_1" tl="B4" linkIndex="17" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_18_0" tl="B4" linkIndex="18" dir="l" state="o"/>
    <connection from="C4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_19_0" tl="B4" linkIndex="19" dir="t" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="R" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_10_1" tl="C3" linkIndex="11" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_12_0" tl="C3" linkIndex="12" dir="l" state="o"/>
    <connection from="C4C3" to="C3C4" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="t" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_15_0" tl="C5" linkIndex="15" dir="r" state="o"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_16_0" tl="C5" linkIndex="16" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_17_0" tl="C5" linkIndex="17" dir="l" state="o"/>
    <connection from="C4C5" to="C5C4" fromLane="1" toLane="1" via=":C5_18_0" tl="C5" linkIndex="18" dir="t" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="O"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="t" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_10_0" tl="B5" linkIndex="10" dir="r" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_11_0" tl="B5" linkIndex="11" dir="s" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_11_1" tl="B5" linkIndex="12" dir="s" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_13_0" tl="B5" linkIndex="13" dir="l" state="o"/>
    <connection from="C5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_14_0" tl="B5" linkIndex="14" dir="t" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="R" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_10_1" tl="C4" linkIndex="11" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_12_0" tl="C4" linkIndex="12" dir="l" state="o"/>
    <connection from="C5C4" to="C4C5" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="t" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_10_0" tl="C6" linkIndex="10" dir="r" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="0" toLane="0" via=":C6_11_0" tl="C6" linkIndex="11" dir="L" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_11_1" tl="C6" linkIndex="12" dir="L" state="o"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_13_0" tl="C6" linkIndex="13" dir="l" state="o"/>
    <connection from="C5C6" to="C6C5" fromLane="1" toLane="1" via=":C6_14_0" tl="C6" linkIndex="14" dir="t" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="l" state="o"/>
    <connection from="C5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_4_0" tl="D5" linkIndex="4" dir="t" state="o"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="r" state="O"/>
    <connection from="C6B6" to="B6A1" fromLane="0" toLane="0" via=":B6_6_0" tl="B6" linkIndex="6" dir="s" state="O"/>
    <connection from="C6B6" to="B6A1" fromLane="1" toLane="1" via=":B6_6_1" tl="B6" linkIndex="7" dir="s" state="O"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_8_0" tl="B6" linkIndex="8" dir="l" state="o"/>
    <connection from="C6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_9_0" tl="B6" linkIndex="9" dir="t" state="o"/>
    <connection from="C6C1" to="C1D1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="L" state="o"/>
    <connection from="C6C1" to="C1B1" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="C6C1" to="C1C6" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="t" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="r" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_6_0" tl="C5" linkIndex="6" dir="R" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_6_1" tl="C5" linkIndex="7" dir="R" state="o"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="l" state="o"/>
    <connection from="C6C5" to="C5C6" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="t" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_14_0" tl="D6" linkIndex="14" dir="r" state="O"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_15_0" tl="D6" linkIndex="15" dir="s" state="O"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_15_1" tl="D6" linkIndex="16" dir="s" state="O"/>
    <connection from="C6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_17_0" tl="D6" linkIndex="17" dir="l" state="o"/>
    <connection from="C6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_18_0" tl="D6" linkIndex="18" dir="t" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="t" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_6_0" tl="D2" linkIndex="6" dir="L" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="t" state="o"/>
    <connection from="D1D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="R" state="o"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="R" state="o"/>
    <connection from="D1D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D6" to="D6D1" fromLane="1" toLane="1" via=":D6_4_0" tl="D6" linkIndex="4" dir="t" state="o"/>
    <connection from="D1E1" to="E1E6" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1E1" to="E1E6" fromLane="1" toLane="1" via=":E1_4_1" tl="E1" linkIndex="5" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_6_0" tl="E1" linkIndex="6" dir="l" state="o"/>
    <connection from="D1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="t" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="t" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" tl="D1" linkIndex="14" dir="r" state="o"/>
    <connection from="D2D1" to="D1D6" fromLane="0" toLane="0" via=":D1_15_0" tl="D1" linkIndex="15" dir="R" state="o"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_15_1" tl="D1" linkIndex="16" dir="R" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_17_0" tl="D1" linkIndex="17" dir="l" state="o"/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1" via=":D1_18_0" tl="D1" linkIndex="18" dir="t" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="L" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3D2" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="t" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_4_1" tl="E2" linkIndex="5" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_6_0" tl="E2" linkIndex="6" dir="l" state="o"/>
    <connection from="D2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="t" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_14_0" tl="C3" linkIndex="14" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_15_0" tl="C3" linkIndex="15" dir="s" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_15_1" tl="C3" linkIndex="16" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_17_0" tl="C3" linkIndex="17" dir="l" state="o"/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_18_0" tl="C3" linkIndex="18" dir="t" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" tl="D2" linkIndex="14" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_15_0" tl="D2" linkIndex="15" dir="R" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_15_1" tl="D2" linkIndex="16" dir="R" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_17_0" tl="D2" linkIndex="17" dir="l" state="o"/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1" via=":D2_18_0" tl="D2" linkIndex="18" dir="t" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="L" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="t" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_6_0" tl="E3" linkIndex="6" dir="t" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_14_0" tl="C4" linkIndex="14" dir="r" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_15_0" tl="C4" linkIndex="15" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_15_1" tl="C4" linkIndex="16" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_17_0" tl="C4" linkIndex="17" dir="l" state="o"/>
    <connection from="D4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_18_0" tl="C4" linkIndex="18" dir="t" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="R" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_10_1" tl="D3" linkIndex="11" dir="R" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_12_0" tl="D3" linkIndex="12" dir="l" state="o"/>
    <connection from="D4D3" to="D3D4" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="t" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_15_0" tl="D5" linkIndex="15" dir="r" state="o"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_16_0" tl="D5" linkIndex="16" dir="L" state="o"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_17_0" tl="D5" linkIndex="17" dir="l" state="o"/>
    <connection from="D4D5" to="D5D4" fromLane="1" toLane="1" via=":D5_18_0" tl="D5" linkIndex="18" dir="t" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_4_1" tl="E4" linkIndex="5" dir="r" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_6_0" tl="E4" linkIndex="6" dir="l" state="o"/>
    <connection from="D4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_7_0" tl="E4" linkIndex="7" dir="t" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_10_0" tl="C5" linkIndex="10" dir="r" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_11_0" tl="C5" linkIndex="11" dir="s" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_11_1" tl="C5" linkIndex="12" dir="s" state="O"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="l" state="o"/>
    <connection from="D5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_14_0" tl="C5" linkIndex="14" dir="t" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="r" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="R" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_10_1" tl="D4" linkIndex="11" dir="R" state="o"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_12_0" tl="D4" linkIndex="12" dir="l" state="o"/>
    <connection from="D5D4" to="D4D5" fromLane="1" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="t" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_10_0" tl="D6" linkIndex="10" dir="r" state="o"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_11_0" tl="D6" linkIndex="11" dir="L" state="o"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_12_0" tl="D6" linkIndex="12" dir="l" state="o"/>
    <connection from="D5D6" to="D6D5" fromLane="1" toLane="1" via=":D6_13_0" tl="D6" linkIndex="13" dir="t" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_0_1" tl="E5" linkIndex="1" dir="r" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_2_0" tl="E5" linkIndex="2" dir="l" state="o"/>
    <connection from="D5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_3_0" tl="E5" linkIndex="3" dir="t" state="o"/>
    <connection from="D6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="r" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_6_0" tl="C6" linkIndex="6" dir="s" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_6_1" tl="C6" linkIndex="7" dir="s" state="O"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_8_0" tl="C6" linkIndex="8" dir="l" state="o"/>
    <connection from="D6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_9_0" tl="C6" linkIndex="9" dir="t" state="o"/>
    <connection from="D6D1" to="D1E1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="r" state="o"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="L" state="o"/>
    <connection from="D6D1" to="D1C1" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="D6D1" to="D1D6" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="t" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="r" state="o"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="R" state="o"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_6_1" tl="D5" linkIndex="7" dir="R" state="o"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="D6D5" to="D5D6" fromLane="1" toLane="1" via=":D5_9_0" tl="D5" linkIndex="9" dir="t" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_8_0" tl="E6" linkIndex="8" dir="r" state="o"/>
    <connection from="D6E6" to="E6E1" fromLane="1" toLane="1" via=":E6_9_0" tl="E6" linkIndex="9" dir="l" state="o"/>
    <connection from="D6E6" to="E6D6" fromLane="1" toLane="1" via=":E6_10_0" tl="E6" linkIndex="10" dir="t" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="E1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="E1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="t" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="L" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_0_1" tl="E2" linkIndex="1" dir="L" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_2_0" tl="E2" linkIndex="2" dir="l" state="o"/>
    <connection from="E1E2" to="E2E1" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="t" state="o"/>
    <connection from="E1E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="R" state="O"/>
    <connection from="E1E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_1" tl="E6" linkIndex="2" dir="R" state="O"/>
    <connection from="E1E6" to="E6E1" fromLane="1" toLane="1" via=":E6_3_0" tl="E6" linkIndex="3" dir="t" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="E2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="t" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E2E1" to="E1E6" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="R" state="O"/>
    <connection from="E2E1" to="E1E6" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="R" state="O"/>
    <connection from="E2E1" to="E1E2" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="t" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="L" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_0_1" tl="E3" linkIndex="1" dir="L" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_2_0" tl="E3" linkIndex="2" dir="l" state="o"/>
    <connection from="E2E3" to="E3E2" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="t" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_14_0" tl="D3" linkIndex="14" dir="r" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_15_0" tl="D3" linkIndex="15" dir="s" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_15_1" tl="D3" linkIndex="16" dir="s" state="O"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_17_0" tl="D3" linkIndex="17" dir="l" state="o"/>
    <connection from="E3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_18_0" tl="D3" linkIndex="18" dir="t" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="R" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_9_1" tl="E2" linkIndex="10" dir="R" state="O"/>
    <connection from="E3E2" to="E2E3" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="t" state="o"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="L" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_0_1" tl="E4" linkIndex="1" dir="L" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_2_0" tl="E4" linkIndex="2" dir="l" state="o"/>
    <connection from="E3E4" to="E4E3" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="t" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_14_0" tl="D4" linkIndex="14" dir="r" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_15_0" tl="D4" linkIndex="15" dir="s" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_15_1" tl="D4" linkIndex="16" dir="s" state="O"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_17_0" tl="D4" linkIndex="17" dir="l" state="o"/>
    <connection from="E4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_18_0" tl="D4" linkIndex="18" dir="t" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_7_0" tl="E3" linkIndex="7" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="R" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_8_1" tl="E3" linkIndex="9" dir="R" state="O"/>
    <connection from="E4E3" to="E3E4" fromLane="1" toLane="1" via=":E3_10_0" tl="E3" linkIndex="10" dir="t" state="o"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_8_0" tl="E5" linkIndex="8" dir="L" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_8_1" tl="E5" linkIndex="9" dir="L" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_10_0" tl="E5" linkIndex="10" dir="l" state="o"/>
    <connection from="E4E5" to="E5E4" fromLane="1" toLane="1" via=":E5_11_0" tl="E5" linkIndex="11" dir="t" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_10_0" tl="D5" linkIndex="10" dir="r" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_11_0" tl="D5" linkIndex="11" dir="s" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_11_1" tl="D5" linkIndex="12" dir="s" state="O"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_13_0" tl="D5" linkIndex="13" dir="l" state="o"/>
    <connection from="E5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_14_0" tl="D5" linkIndex="14" dir="t" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="R" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_9_1" tl="E4" linkIndex="10" dir="R" state="O"/>
    <connection from="E5E4" to="E4E5" fromLane="1" toLane="1" via=":E4_11_0" tl="E4" linkIndex="11" dir="t" state="o"/>
    <connection from="E5E6" to="E6E1" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="L" state="O"/>
    <connection from="E5E6" to="E6E1" fromLane="1" toLane="1" via=":E6_4_1" tl="E6" linkIndex="5" dir="L" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_6_0" tl="E6" linkIndex="6" dir="l" state="o"/>
    <connection from="E5E6" to="E6E5" fromLane="1" toLane="1" via=":E6_7_0" tl="E6" linkIndex="7" dir="t" state="o"/>
    <connection from="E6D6" to="D6D1" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="r" state="O"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_6_0" tl="D6" linkIndex="6" dir="s" state="O"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_6_1" tl="D6" linkIndex="7" dir="s" state="O"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_8_0" tl="D6" linkIndex="8" dir="l" state="o"/>
    <connection from="E6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_9_0" tl="D6" linkIndex="9" dir="t" state="o"/>
    <connection from="E6E1" to="E1E2" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="L" state="O"/>
    <connection from="E6E1" to="E1E2" fromLane="1" toLane="1" via=":E1_0_1" tl="E1" linkIndex="1" dir="L" state="O"/>
    <connection from="E6E1" to="E1D1" fromLane="1" toLane="1" via=":E1_2_0" tl="E1" linkIndex="2" dir="l" state="o"/>
    <connection from="E6E1" to="E1E6" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="t" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_5_0" tl="E5" linkIndex="5" dir="R" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_5_1" tl="E5" linkIndex="6" dir="R" state="O"/>
    <connection from="E6E5" to="E5E6" fromLane="1" toLane="1" via=":E5_7_0" tl="E5" linkIndex="7" dir="t" state="o"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B6" fromLane="0" toLane="1" via=":A1_42_0" dir="L" state="m"/>
    <connection from=":A1_42" to="A1B6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="1" via=":A1_43_0" dir="l" state="m"/>
    <connection from=":A1_43" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B2" fromLane="0" toLane="1" via=":A1_44_0" dir="t" state="m"/>
    <connection from=":A1_44" to="A1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_7" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_8" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B5" fromLane="0" toLane="1" via=":A1_45_0" dir="L" state="m"/>
    <connection from=":A1_45" to="A1B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_12" to="A1B6" fromLane="0" toLane="1" via=":A1_46_0" dir="l" state="m"/>
    <connection from=":A1_46" to="A1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" via=":A1_47_0" dir="t" state="m"/>
    <connection from=":A1_47" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_14" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_15" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_16" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_18" to="A1B4" fromLane="0" toLane="1" via=":A1_48_0" dir="L" state="m"/>
    <connection from=":A1_48" to="A1B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_19" to="A1B5" fromLane="0" toLane="1" via=":A1_49_0" dir="l" state="m"/>
    <connection from=":A1_49" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_20" to="A1B6" fromLane="0" toLane="1" via=":A1_50_0" dir="t" state="m"/>
    <connection from=":A1_50" to="A1B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_21" to="A1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_22" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_23" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_23" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_25" to="A1B3" fromLane="0" toLane="1" via=":A1_51_0" dir="L" state="m"/>
    <connection from=":A1_51" to="A1B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_26" to="A1B4" fromLane="0" toLane="1" via=":A1_52_0" dir="l" state="m"/>
    <connection from=":A1_52" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_27" to="A1B5" fromLane="0" toLane="1" via=":A1_53_0" dir="t" state="m"/>
    <connection from=":A1_53" to="A1B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_28" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_29" to="A1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_30" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_30" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_32" to="A1B2" fromLane="0" toLane="1" via=":A1_54_0" dir="L" state="m"/>
    <connection from=":A1_54" to="A1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_33" to="A1B3" fromLane="0" toLane="1" via=":A1_55_0" dir="l" state="m"/>
    <connection from=":A1_55" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_34" to="A1B4" fromLane="0" toLane="1" via=":A1_56_0" dir="t" state="m"/>
    <connection from=":A1_56" to="A1B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_35" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_36" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_37" to="A1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_37" to="A1B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_39" to="A1B1" fromLane="0" toLane="1" via=":A1_57_0" dir="L" state="m"/>
    <connection from=":A1_57" to="A1B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_40" to="A1B2" fromLane="0" toLane="1" via=":A1_58_0" dir="l" state="m"/>
    <connection from=":A1_58" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_41" to="A1B3" fromLane="0" toLane="1" via=":A1_59_0" dir="t" state="m"/>
    <connection from=":A1_59" to="A1B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B6" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="t" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="1" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B6" fromLane="0" toLane="1" via=":B1_22_0" dir="t" state="m"/>
    <connection from=":B1_22" to="B1B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_9" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_12" to="B1B2" fromLane="0" toLane="1" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" via=":B1_24_0" dir="t" state="m"/>
    <connection from=":B1_24" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_15" to="B1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_15" to="B1B6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="1" via=":B1_25_0" dir="l" state="m"/>
    <connection from=":B1_25" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" via=":B1_26_0" dir="t" state="m"/>
    <connection from=":B1_26" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="1" via=":B2_19_0" dir="t" state="m"/>
    <connection from=":B2_19" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_7" to="B2A1" fromLane="0" toLane="1" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_12" to="B2B3" fromLane="0" toLane="1" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_13" to="B2A1" fromLane="0" toLane="1" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_14" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" via=":B2_24_0" dir="l" state="m"/>
    <connection from=":B2_24" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_17" to="B2B3" fromLane="0" toLane="1" via=":B2_25_0" dir="t" state="m"/>
    <connection from=":B2_25" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="1" via=":B3_19_0" dir="t" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="1" via=":B3_20_0" dir="l" state="m"/>
    <connection from=":B3_20" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" via=":B3_21_0" dir="t" state="m"/>
    <connection from=":B3_21" to="B3A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_9" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_11" to="B3C3" fromLane="0" toLane="1" via=":B3_22_0" dir="l" state="m"/>
    <connection from=":B3_22" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="1" via=":B3_23_0" dir="t" state="m"/>
    <connection from=":B3_23" to="B3B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_14" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_14" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_16" to="B3B2" fromLane="0" toLane="1" via=":B3_24_0" dir="l" state="m"/>
    <connection from=":B3_24" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_17" to="B3C3" fromLane="0" toLane="1" via=":B3_25_0" dir="t" state="m"/>
    <connection from=":B3_25" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B4_3" to="B4A1" fromLane="0" toLane="1" via=":B4_20_0" dir="l" state="m"/>
    <connection from=":B4_20" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="1" via=":B4_21_0" dir="t" state="m"/>
    <connection from=":B4_21" to="B4B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_8" to="B4B5" fromLane="0" toLane="1" via=":B4_22_0" dir="l" state="m"/>
    <connection from=":B4_22" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_9" to="B4A1" fromLane="0" toLane="1" via=":B4_23_0" dir="t" state="m"/>
    <connection from=":B4_23" to="B4A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="1" via=":B4_24_0" dir="l" state="m"/>
    <connection from=":B4_24" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_14" to="B4B5" fromLane="0" toLane="1" via=":B4_25_0" dir="t" state="m"/>
    <connection from=":B4_25" to="B4B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_16" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_16" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_18" to="B4B3" fromLane="0" toLane="1" via=":B4_26_0" dir="l" state="m"/>
    <connection from=":B4_26" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_19" to="B4C4" fromLane="0" toLane="1" via=":B4_27_0" dir="t" state="m"/>
    <connection from=":B4_27" to="B4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="1" via=":B5_20_0" dir="l" state="m"/>
    <connection from=":B5_20" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="1" via=":B5_21_0" dir="t" state="m"/>
    <connection from=":B5_21" to="B5A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_5" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_6" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_6" to="B5B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="1" via=":B5_22_0" dir="l" state="m"/>
    <connection from=":B5_22" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="0" toLane="1" via=":B5_23_0" dir="t" state="m"/>
    <connection from=":B5_23" to="B5B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_10" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_11" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_13" to="B5B4" fromLane="0" toLane="1" via=":B5_24_0" dir="l" state="m"/>
    <connection from=":B5_24" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_14" to="B5C5" fromLane="0" toLane="1" via=":B5_25_0" dir="t" state="m"/>
    <connection from=":B5_25" to="B5C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_15" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_16" to="B5B6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_16" to="B5B6" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":B5_18" to="B5A1" fromLane="0" toLane="1" via=":B5_26_0" dir="l" state="m"/>
    <connection from=":B5_26" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_19" to="B5B4" fromLane="0" toLane="1" via=":B5_27_0" dir="t" state="m"/>
    <connection from=":B5_27" to="B5B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_0" to="B6A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_19_0" dir="l" state="m"/>
    <connection from=":B6_19" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B1" fromLane="0" toLane="1" via=":B6_20_0" dir="t" state="m"/>
    <connection from=":B6_20" to="B6B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_5" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_6" to="B6A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_6" to="B6A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_8" to="B6B5" fromLane="0" toLane="1" via=":B6_21_0" dir="l" state="m"/>
    <connection from=":B6_21" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_9" to="B6C6" fromLane="0" toLane="1" via=":B6_22_0" dir="t" state="m"/>
    <connection from=":B6_22" to="B6C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_11" to="B6B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B6_12" to="B6A1" fromLane="0" toLane="1" via=":B6_23_0" dir="l" state="m"/>
    <connection from=":B6_23" to="B6A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_13" to="B6B5" fromLane="0" toLane="1" via=":B6_24_0" dir="t" state="m"/>
    <connection from=":B6_24" to="B6B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_14" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_15" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_15" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_17" to="B6B1" fromLane="0" toLane="1" via=":B6_25_0" dir="l" state="m"/>
    <connection from=":B6_25" to="B6B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_18" to="B6A1" fromLane="0" toLane="1" via=":B6_26_0" dir="t" state="m"/>
    <connection from=":B6_26" to="B6A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C6" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="t" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="1" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1C6" fromLane="0" toLane="1" via=":C1_22_0" dir="t" state="m"/>
    <connection from=":C1_22" to="C1C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_9" to="C1C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="1" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" via=":C1_24_0" dir="t" state="m"/>
    <connection from=":C1_24" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_15" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_15" to="C1C6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="1" via=":C1_25_0" dir="l" state="m"/>
    <connection from=":C1_25" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" via=":C1_26_0" dir="t" state="m"/>
    <connection from=":C1_26" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="1" via=":C2_19_0" dir="t" state="m"/>
    <connection from=":C2_19" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_12" to="C2C3" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_17" to="C2C3" fromLane="0" toLane="1" via=":C2_25_0" dir="t" state="m"/>
    <connection from=":C2_25" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="1" via=":C3_20_0" dir="t" state="m"/>
    <connection from=":C3_20" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="1" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" via=":C3_22_0" dir="t" state="m"/>
    <connection from=":C3_22" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_9" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_10" to="C3C2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="1" via=":C3_23_0" dir="l" state="m"/>
    <connection from=":C3_23" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_13" to="C3C4" fromLane="0" toLane="1" via=":C3_24_0" dir="t" state="m"/>
    <connection from=":C3_24" to="C3C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_14" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_15" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_15" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" via=":C3_25_0" dir="l" state="m"/>
    <connection from=":C3_25" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_18" to="C3D3" fromLane="0" toLane="1" via=":C3_26_0" dir="t" state="m"/>
    <connection from=":C3_26" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="1" via=":C4_20_0" dir="t" state="m"/>
    <connection from=":C4_20" to="C4C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="1" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="1" via=":C4_22_0" dir="t" state="m"/>
    <connection from=":C4_22" to="C4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_9" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_10" to="C4C3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="1" via=":C4_23_0" dir="l" state="m"/>
    <connection from=":C4_23" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_13" to="C4C5" fromLane="0" toLane="1" via=":C4_24_0" dir="t" state="m"/>
    <connection from=":C4_24" to="C4C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_14" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_15" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_15" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" via=":C4_25_0" dir="l" state="m"/>
    <connection from=":C4_25" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_18" to="C4D4" fromLane="0" toLane="1" via=":C4_26_0" dir="t" state="m"/>
    <connection from=":C4_26" to="C4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="1" via=":C5_20_0" dir="t" state="m"/>
    <connection from=":C5_20" to="C5B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_6" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_6" to="C5C4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="1" via=":C5_21_0" dir="l" state="m"/>
    <connection from=":C5_21" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C6" fromLane="0" toLane="1" via=":C5_22_0" dir="t" state="m"/>
    <connection from=":C5_22" to="C5C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_10" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_13" to="C5C4" fromLane="0" toLane="1" via=":C5_23_0" dir="l" state="m"/>
    <connection from=":C5_23" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_14" to="C5D5" fromLane="0" toLane="1" via=":C5_24_0" dir="t" state="m"/>
    <connection from=":C5_24" to="C5D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_15" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_16" to="C5C6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_17" to="C5B5" fromLane="0" toLane="1" via=":C5_25_0" dir="l" state="m"/>
    <connection from=":C5_25" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_18" to="C5C4" fromLane="0" toLane="1" via=":C5_26_0" dir="t" state="m"/>
    <connection from=":C5_26" to="C5C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_20_0" dir="l" state="m"/>
    <connection from=":C6_20" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="1" via=":C6_21_0" dir="t" state="m"/>
    <connection from=":C6_21" to="C6C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_5" to="C6C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_6" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_6" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_8" to="C6C5" fromLane="0" toLane="1" via=":C6_22_0" dir="l" state="m"/>
    <connection from=":C6_22" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_9" to="C6D6" fromLane="0" toLane="1" via=":C6_23_0" dir="t" state="m"/>
    <connection from=":C6_23" to="C6D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_11" to="C6C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_11" to="C6C1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C6_13" to="C6B6" fromLane="0" toLane="1" via=":C6_24_0" dir="l" state="m"/>
    <connection from=":C6_24" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_14" to="C6C5" fromLane="0" toLane="1" via=":C6_25_0" dir="t" state="m"/>
    <connection from=":C6_25" to="C6C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_15" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_16" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_18" to="C6C1" fromLane="0" toLane="1" via=":C6_26_0" dir="l" state="m"/>
    <connection from=":C6_26" to="C6C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_19" to="C6B6" fromLane="0" toLane="1" via=":C6_27_0" dir="t" state="m"/>
    <connection from=":C6_27" to="C6B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="t" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_5" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_6" to="D1D2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="1" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1D6" fromLane="0" toLane="1" via=":D1_22_0" dir="t" state="m"/>
    <connection from=":D1_22" to="D1D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_9" to="D1D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_12" to="D1D2" fromLane="0" toLane="1" via=":D1_23_0" dir="l" state="m"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="1" via=":D1_24_0" dir="t" state="m"/>
    <connection from=":D1_24" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_15" to="D1D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_15" to="D1D6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D1_17" to="D1E1" fromLane="0" toLane="1" via=":D1_25_0" dir="l" state="m"/>
    <connection from=":D1_25" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" via=":D1_26_0" dir="t" state="m"/>
    <connection from=":D1_26" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="t" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_5" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2D3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="1" via=":D2_21_0" dir="l" state="m"/>
    <connection from=":D2_21" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="t" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_12" to="D2D3" fromLane="0" toLane="1" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="1" via=":D2_24_0" dir="t" state="m"/>
    <connection from=":D2_24" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D2_17" to="D2E2" fromLane="0" toLane="1" via=":D2_25_0" dir="l" state="m"/>
    <connection from=":D2_25" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" via=":D2_26_0" dir="t" state="m"/>
    <connection from=":D2_26" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_0" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="1" via=":D3_20_0" dir="t" state="m"/>
    <connection from=":D3_20" to="D3D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="1" via=":D3_22_0" dir="t" state="m"/>
    <connection from=":D3_22" to="D3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_10" to="D3D2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D3_12" to="D3E3" fromLane="0" toLane="1" via=":D3_23_0" dir="l" state="m"/>
    <connection from=":D3_23" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_13" to="D3D4" fromLane="0" toLane="1" via=":D3_24_0" dir="t" state="m"/>
    <connection from=":D3_24" to="D3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_14" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_15" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_15" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" via=":D3_25_0" dir="l" state="m"/>
    <connection from=":D3_25" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_18" to="D3E3" fromLane="0" toLane="1" via=":D3_26_0" dir="t" state="m"/>
    <connection from=":D3_26" to="D3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="1" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="1" via=":D4_20_0" dir="t" state="m"/>
    <connection from=":D4_20" to="D4D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_4" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="1" via=":D4_21_0" dir="l" state="m"/>
    <connection from=":D4_21" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" via=":D4_22_0" dir="t" state="m"/>
    <connection from=":D4_22" to="D4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_9" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_10" to="D4D3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D4_12" to="D4E4" fromLane="0" toLane="1" via=":D4_23_0" dir="l" state="m"/>
    <connection from=":D4_23" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_13" to="D4D5" fromLane="0" toLane="1" via=":D4_24_0" dir="t" state="m"/>
    <connection from=":D4_24" to="D4D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_14" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_15" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_15" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_17" to="D4D3" fromLane="0" toLane="1" via=":D4_25_0" dir="l" state="m"/>
    <connection from=":D4_25" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_18" to="D4E4" fromLane="0" toLane="1" via=":D4_26_0" dir="t" state="m"/>
    <connection from=":D4_26" to="D4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="1" via=":D5_19_0" dir="l" state="m"/>
    <connection from=":D5_19" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="1" via=":D5_20_0" dir="t" state="m"/>
    <connection from=":D5_20" to="D5C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_8" to="D5E5" fromLane="0" toLane="1" via=":D5_21_0" dir="l" state="m"/>
    <connection from=":D5_21" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_9" to="D5D6" fromLane="0" toLane="1" via=":D5_22_0" dir="t" state="m"/>
    <connection from=":D5_22" to="D5D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_10" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_11" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_11" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_13" to="D5D4" fromLane="0" toLane="1" via=":D5_23_0" dir="l" state="m"/>
    <connection from=":D5_23" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_14" to="D5E5" fromLane="0" toLane="1" via=":D5_24_0" dir="t" state="m"/>
    <connection from=":D5_24" to="D5E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_15" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_16" to="D5D6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D5_17" to="D5C5" fromLane="0" toLane="1" via=":D5_25_0" dir="l" state="m"/>
    <connection from=":D5_25" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_18" to="D5D4" fromLane="0" toLane="1" via=":D5_26_0" dir="t" state="m"/>
    <connection from=":D5_26" to="D5D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" via=":D6_19_0" dir="l" state="m"/>
    <connection from=":D6_19" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D1" fromLane="0" toLane="1" via=":D6_20_0" dir="t" state="m"/>
    <connection from=":D6_20" to="D6D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_5" to="D6D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_6" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_6" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_8" to="D6D5" fromLane="0" toLane="1" via=":D6_21_0" dir="l" state="m"/>
    <connection from=":D6_21" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_9" to="D6E6" fromLane="0" toLane="1" via=":D6_22_0" dir="t" state="m"/>
    <connection from=":D6_22" to="D6E6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_10" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_11" to="D6D1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D6_12" to="D6C6" fromLane="0" toLane="1" via=":D6_23_0" dir="l" state="m"/>
    <connection from=":D6_23" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_13" to="D6D5" fromLane="0" toLane="1" via=":D6_24_0" dir="t" state="m"/>
    <connection from=":D6_24" to="D6D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_14" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_15" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_15" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_17" to="D6D1" fromLane="0" toLane="1" via=":D6_25_0" dir="l" state="m"/>
    <connection from=":D6_25" to="D6D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_18" to="D6C6" fromLane="0" toLane="1" via=":D6_26_0" dir="t" state="m"/>
    <connection from=":D6_26" to="D6C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E1_2" to="E1D1" fromLane="0" toLane="1" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E6" fromLane="0" toLane="1" via=":E1_13_0" dir="t" state="m"/>
    <connection from=":E1_13" to="E1E6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_4" to="E1E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1E6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E1_6" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_7" to="E1D1" fromLane="0" toLane="1" via=":E1_14_0" dir="t" state="m"/>
    <connection from=":E1_14" to="E1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E1_9" to="E1E6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="1" via=":E1_15_0" dir="t" state="m"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E2_2" to="E2D2" fromLane="0" toLane="1" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E1" fromLane="0" toLane="1" via=":E2_13_0" dir="t" state="m"/>
    <connection from=":E2_13" to="E2E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E2_6" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_7" to="E2D2" fromLane="0" toLane="1" via=":E2_14_0" dir="t" state="m"/>
    <connection from=":E2_14" to="E2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="1" via=":E2_15_0" dir="t" state="m"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E3_2" to="E3D3" fromLane="0" toLane="1" via=":E3_11_0" dir="l" state="m"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E2" fromLane="0" toLane="1" via=":E3_12_0" dir="t" state="m"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_4" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="1" via=":E3_13_0" dir="t" state="m"/>
    <connection from=":E3_13" to="E3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_7" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E3_10" to="E3E4" fromLane="0" toLane="1" via=":E3_14_0" dir="t" state="m"/>
    <connection from=":E3_14" to="E3E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E4_2" to="E4D4" fromLane="0" toLane="1" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_3" to="E4E3" fromLane="0" toLane="1" via=":E4_13_0" dir="t" state="m"/>
    <connection from=":E4_13" to="E4E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_4" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4E3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E4_6" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_7" to="E4D4" fromLane="0" toLane="1" via=":E4_14_0" dir="t" state="m"/>
    <connection from=":E4_14" to="E4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E4_11" to="E4E5" fromLane="0" toLane="1" via=":E4_15_0" dir="t" state="m"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_0" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_0" to="E5E4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E5_2" to="E5E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_3" to="E5D5" fromLane="0" toLane="1" via=":E5_12_0" dir="t" state="m"/>
    <connection from=":E5_12" to="E5D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_4" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E5_7" to="E5E6" fromLane="0" toLane="1" via=":E5_13_0" dir="t" state="m"/>
    <connection from=":E5_13" to="E5E6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_8" to="E5E6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E5_8" to="E5E6" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E5_10" to="E5D5" fromLane="0" toLane="1" via=":E5_14_0" dir="l" state="m"/>
    <connection from=":E5_14" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_11" to="E5E4" fromLane="0" toLane="1" via=":E5_15_0" dir="t" state="m"/>
    <connection from=":E5_15" to="E5E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E6_3" to="E6E1" fromLane="0" toLane="1" via=":E6_11_0" dir="t" state="m"/>
    <connection from=":E6_11" to="E6E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_4" to="E6E1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E6_4" to="E6E1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E6_6" to="E6D6" fromLane="0" toLane="1" via=":E6_12_0" dir="l" state="m"/>
    <connection from=":E6_12" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_7" to="E6E5" fromLane="0" toLane="1" via=":E6_13_0" dir="t" state="m"/>
    <connection from=":E6_13" to="E6E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_8" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_9" to="E6E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_10" to="E6D6" fromLane="0" toLane="1" via=":E6_14_0" dir="t" state="m"/>
    <connection from=":E6_14" to="E6D6" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
