<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T04:15:21.160084+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="corridor.nod.xml"/>
        <edge-files value="corridor.edg.xml"/>
        <connection-files value="corridor.con.xml"/>
    </input>

    <output>
        <output-file value="corridor.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-25.00,64000.00,0.00" origBoundary="0.00,-25.00,64000.00,0.00" projParameter="!"/>

    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="36.11" length="0.10" shape="2000.00,-4.80,100.00 2000.00,-4.80,100.00"/>
        <lane id=":C1_0_1" index="1" speed="36.11" length="0.10" shape="2000.00,-1.60,100.00 2000.00,-1.60,100.00"/>
    </edge>
    <edge id=":C10_0" function="internal">
        <lane id=":C10_0_0" index="0" speed="36.11" length="0.10" shape="16000.00,-4.80,155.00 16000.00,-4.80,155.00"/>
        <lane id=":C10_0_1" index="1" speed="36.11" length="0.10" shape="16000.00,-1.60,155.00 16000.00,-1.60,155.00"/>
    </edge>
    <edge id=":C11_0" function="internal">
        <lane id=":C11_0_0" index="0" speed="36.11" length="3.00" shape="17498.50,-4.80,155.00 17501.50,-4.80,155.00"/>
        <lane id=":C11_0_1" index="1" speed="36.11" length="3.00" shape="17498.50,-1.60,155.00 17501.50,-1.60,155.00"/>
    </edge>
    <edge id=":C11_2" function="internal">
        <lane id=":C11_2_0" index="0" speed="29.16" length="3.00" shape="17498.50,-8.00,155.00 17501.50,-8.00,155.00"/>
    </edge>
    <edge id=":C12_0" function="internal">
        <lane id=":C12_0_0" index="0" speed="36.11" length="8.00" shape="17896.00,-4.80,155.00 17904.00,-4.80,155.00"/>
        <lane id=":C12_0_1" index="1" speed="36.11" length="8.00" shape="17896.00,-1.60,155.00 17904.00,-1.60,155.00"/>
    </edge>
    <edge id=":C13_0" function="internal">
        <lane id=":C13_0_0" index="0" speed="36.11" length="0.10" shape="18500.00,-4.80,155.00 18500.00,-4.80,155.00"/>
        <lane id=":C13_0_1" index="1" speed="36.11" length="0.10" shape="18500.00,-1.60,155.00 18500.00,-1.60,155.00"/>
    </edge>
    <edge id=":C14_0" function="internal">
        <lane id=":C14_0_0" index="0" speed="36.11" length="0.10" shape="20000.00,-4.80,125.00 20000.00,-4.80,125.00"/>
        <lane id=":C14_0_1" index="1" speed="36.11" length="0.10" shape="20000.00,-1.60,125.00 20000.00,-1.60,125.00"/>
    </edge>
    <edge id=":C15_0" function="internal">
        <lane id=":C15_0_0" index="0" speed="36.11" length="0.10" shape="21000.00,-4.80,135.00 21000.00,-4.80,135.00"/>
        <lane id=":C15_0_1" index="1" speed="36.11" length="0.10" shape="21000.00,-1.60,135.00 21000.00,-1.60,135.00"/>
    </edge>
    <edge id=":C16_0" function="internal">
        <lane id=":C16_0_0" index="0" speed="36.11" length="0.10" shape="23000.00,-4.80,85.00 23000.00,-4.80,85.00"/>
        <lane id=":C16_0_1" index="1" speed="36.11" length="0.10" shape="23000.00,-1.60,85.00 23000.00,-1.60,85.00"/>
    </edge>
    <edge id=":C17_0" function="internal">
        <lane id=":C17_0_0" index="0" speed="36.11" length="8.27" shape="23696.00,-4.80,85.00 23698.46,-5.30,85.00 23700.00,-6.40,85.00 23701.54,-7.50,85.00 23704.00,-8.00,85.00"/>
        <lane id=":C17_0_1" index="1" speed="36.11" length="8.27" shape="23696.00,-4.80,85.00 23704.00,-4.80,85.00"/>
        <lane id=":C17_0_2" index="2" speed="36.11" length="8.27" shape="23696.00,-1.60,85.00 23704.00,-1.60,85.00"/>
    </edge>
    <edge id=":C18_0" function="internal">
        <lane id=":C18_0_0" index="0" speed="29.16" length="3.00" shape="23998.50,-8.00,85.00 24001.50,-8.00,85.00"/>
    </edge>
    <edge id=":C18_1" function="internal">
        <lane id=":C18_1_0" index="0" speed="36.11" length="3.00" shape="23998.50,-4.80,85.00 24001.50,-4.80,85.00"/>
        <lane id=":C18_1_1" index="1" speed="36.11" length="3.00" shape="23998.50,-1.60,85.00 24001.50,-1.60,85.00"/>
    </edge>
    <edge id=":C19_0" function="internal">
        <lane id=":C19_0_0" index="0" speed="36.11" length="0.10" shape="25000.00,-4.80,85.00 25000.00,-4.80,85.00"/>
        <lane id=":C19_0_1" index="1" speed="36.11" length="0.10" shape="25000.00,-1.60,85.00 25000.00,-1.60,85.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="36.11" length="0.10" shape="4000.00,-4.80,140.00 4000.00,-4.80,140.00"/>
        <lane id=":C2_0_1" index="1" speed="36.11" length="0.10" shape="4000.00,-1.60,140.00 4000.00,-1.60,140.00"/>
    </edge>
    <edge id=":C20_0" function="internal">
        <lane id=":C20_0_0" index="0" speed="36.11" length="0.10" shape="27000.00,-4.80,135.00 27000.00,-4.80,135.00"/>
        <lane id=":C20_0_1" index="1" speed="36.11" length="0.10" shape="27000.00,-1.60,135.00 27000.00,-1.60,135.00"/>
    </edge>
    <edge id=":C21_0" function="internal">
        <lane id=":C21_0_0" index="0" speed="36.11" length="0.10" shape="28000.00,-4.80,125.00 28000.00,-4.80,125.00"/>
        <lane id=":C21_0_1" index="1" speed="36.11" length="0.10" shape="28000.00,-1.60,125.00 28000.00,-1.60,125.00"/>
    </edge>
    <edge id=":C22_0" function="internal">
        <lane id=":C22_0_0" index="0" speed="36.11" length="3.00" shape="29498.50,-4.80,125.00 29501.50,-4.80,125.00"/>
        <lane id=":C22_0_1" index="1" speed="36.11" length="3.00" shape="29498.50,-1.60,125.00 29501.50,-1.60,125.00"/>
    </edge>
    <edge id=":C22_2" function="internal">
        <lane id=":C22_2_0" index="0" speed="29.16" length="3.00" shape="29498.50,-8.00,125.00 29501.50,-8.00,125.00"/>
    </edge>
    <edge id=":C23_0" function="internal">
        <lane id=":C23_0_0" index="0" speed="36.11" length="8.00" shape="29896.00,-4.80,125.00 29904.00,-4.80,125.00"/>
        <lane id=":C23_0_1" index="1" speed="36.11" length="8.00" shape="29896.00,-1.60,125.00 29904.00,-1.60,125.00"/>
    </edge>
    <edge id=":C24_0" function="internal">
        <lane id=":C24_0_0" index="0" speed="36.11" length="0.10" shape="30500.00,-4.80,125.00 30500.00,-4.80,125.00"/>
        <lane id=":C24_0_1" index="1" speed="36.11" length="0.10" shape="30500.00,-1.60,125.00 30500.00,-1.60,125.00"/>
    </edge>
    <edge id=":C25_0" function="internal">
        <lane id=":C25_0_0" index="0" speed="36.11" length="0.10" shape="33500.00,-4.80,35.00 33500.00,-4.80,35.00"/>
        <lane id=":C25_0_1" index="1" speed="36.11" length="0.10" shape="33500.00,-1.60,35.00 33500.00,-1.60,35.00"/>
    </edge>
    <edge id=":C26_0" function="internal">
        <lane id=":C26_0_0" index="0" speed="36.11" length="8.27" shape="35696.00,-4.80,35.00 35698.46,-5.30,35.00 35700.00,-6.40,35.00 35701.54,-7.50,35.00 35704.00,-8.00,35.00"/>
        <lane id=":C26_0_1" index="1" speed="36.11" length="8.27" shape="35696.00,-4.80,35.00 35704.00,-4.80,35.00"/>
        <lane id=":C26_0_2" index="2" speed="36.11" length="8.27" shape="35696.00,-1.60,35.00 35704.00,-1.60,35.00"/>
    </edge>
    <edge id=":C27_0" function="internal">
        <lane id=":C27_0_0" index="0" speed="29.16" length="3.00" shape="35998.50,-8.00,35.00 36001.50,-8.00,35.00"/>
    </edge>
    <edge id=":C27_1" function="internal">
        <lane id=":C27_1_0" index="0" speed="36.11" length="3.00" shape="35998.50,-4.80,35.00 36001.50,-4.80,35.00"/>
        <lane id=":C27_1_1" index="1" speed="36.11" length="3.00" shape="35998.50,-1.60,35.00 36001.50,-1.60,35.00"/>
    </edge>
    <edge id=":C28_0" function="internal">
        <lane id=":C28_0_0" index="0" speed="36.11" length="0.10" shape="37000.00,-4.80,35.00 37000.00,-4.80,35.00"/>
        <lane id=":C28_0_1" index="1" speed="36.11" length="0.10" shape="37000.00,-1.60,35.00 37000.00,-1.60,35.00"/>
    </edge>
    <edge id=":C29_0" function="internal">
        <lane id=":C29_0_0" index="0" speed="36.11" length="0.10" shape="39000.00,-4.80,95.00 39000.00,-4.80,95.00"/>
        <lane id=":C29_0_1" index="1" speed="36.11" length="0.10" shape="39000.00,-1.60,95.00 39000.00,-1.60,95.00"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="36.11" length="3.00" shape="5998.50,-4.80,140.00 6001.50,-4.80,140.00"/>
        <lane id=":C3_0_1" index="1" speed="36.11" length="3.00" shape="5998.50,-1.60,140.00 6001.50,-1.60,140.00"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="29.16" length="3.00" shape="5998.50,-8.00,140.00 6001.50,-8.00,140.00"/>
    </edge>
    <edge id=":C30_0" function="internal">
        <lane id=":C30_0_0" index="0" speed="36.11" length="0.10" shape="40000.00,-4.80,110.00 40000.00,-4.80,110.00"/>
        <lane id=":C30_0_1" index="1" speed="36.11" length="0.10" shape="40000.00,-1.60,110.00 40000.00,-1.60,110.00"/>
    </edge>
    <edge id=":C31_0" function="internal">
        <lane id=":C31_0_0" index="0" speed="36.11" length="3.00" shape="41498.50,-4.80,110.00 41501.50,-4.80,110.00"/>
        <lane id=":C31_0_1" index="1" speed="36.11" length="3.00" shape="41498.50,-1.60,110.00 41501.50,-1.60,110.00"/>
    </edge>
    <edge id=":C31_2" function="internal">
        <lane id=":C31_2_0" index="0" speed="29.16" length="3.00" shape="41498.50,-8.00,110.00 41501.50,-8.00,110.00"/>
    </edge>
    <edge id=":C32_0" function="internal">
        <lane id=":C32_0_0" index="0" speed="36.11" length="8.00" shape="41896.00,-4.80,110.00 41904.00,-4.80,110.00"/>
        <lane id=":C32_0_1" index="1" speed="36.11" length="8.00" shape="41896.00,-1.60,110.00 41904.00,-1.60,110.00"/>
    </edge>
    <edge id=":C33_0" function="internal">
        <lane id=":C33_0_0" index="0" speed="36.11" length="0.10" shape="42500.00,-4.80,110.00 42500.00,-4.80,110.00"/>
        <lane id=":C33_0_1" index="1" speed="36.11" length="0.10" shape="42500.00,-1.60,110.00 42500.00,-1.60,110.00"/>
    </edge>
    <edge id=":C34_0" function="internal">
        <lane id=":C34_0_0" index="0" speed="36.11" length="0.10" shape="44000.00,-4.80,80.00 44000.00,-4.80,80.00"/>
        <lane id=":C34_0_1" index="1" speed="36.11" length="0.10" shape="44000.00,-1.60,80.00 44000.00,-1.60,80.00"/>
    </edge>
    <edge id=":C35_0" function="internal">
        <lane id=":C35_0_0" index="0" speed="36.11" length="0.10" shape="46000.00,-4.80,120.00 46000.00,-4.80,120.00"/>
        <lane id=":C35_0_1" index="1" speed="36.11" length="0.10" shape="46000.00,-1.60,120.00 46000.00,-1.60,120.00"/>
    </edge>
    <edge id=":C36_0" function="internal">
        <lane id=":C36_0_0" index="0" speed="36.11" length="8.27" shape="47696.00,-4.80,120.00 47698.46,-5.30,120.00 47700.00,-6.40,120.00 47701.54,-7.50,120.00 47704.00,-8.00,120.00"/>
        <lane id=":C36_0_1" index="1" speed="36.11" length="8.27" shape="47696.00,-4.80,120.00 47704.00,-4.80,120.00"/>
        <lane id=":C36_0_2" index="2" speed="36.11" length="8.27" shape="47696.00,-1.60,120.00 47704.00,-1.60,120.00"/>
    </edge>
    <edge id=":C37_0" function="internal">
        <lane id=":C37_0_0" index="0" speed="29.16" length="3.00" shape="47998.50,-8.00,120.00 48001.50,-8.00,120.00"/>
    </edge>
    <edge id=":C37_1" function="internal">
        <lane id=":C37_1_0" index="0" speed="36.11" length="3.00" shape="47998.50,-4.80,120.00 48001.50,-4.80,120.00"/>
        <lane id=":C37_1_1" index="1" speed="36.11" length="3.00" shape="47998.50,-1.60,120.00 48001.50,-1.60,120.00"/>
    </edge>
    <edge id=":C38_0" function="internal">
        <lane id=":C38_0_0" index="0" speed="36.11" length="0.10" shape="48800.00,-4.80,120.00 48800.00,-4.80,120.00"/>
        <lane id=":C38_0_1" index="1" speed="36.11" length="0.10" shape="48800.00,-1.60,120.00 48800.00,-1.60,120.00"/>
    </edge>
    <edge id=":C39_0" function="internal">
        <lane id=":C39_0_0" index="0" speed="36.11" length="0.10" shape="51300.00,-4.80,70.00 51300.00,-4.80,70.00"/>
        <lane id=":C39_0_1" index="1" speed="36.11" length="0.10" shape="51300.00,-1.60,70.00 51300.00,-1.60,70.00"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="36.11" length="8.00" shape="6396.00,-4.80,140.00 6404.00,-4.80,140.00"/>
        <lane id=":C4_0_1" index="1" speed="36.11" length="8.00" shape="6396.00,-1.60,140.00 6404.00,-1.60,140.00"/>
    </edge>
    <edge id=":C40_0" function="internal">
        <lane id=":C40_0_0" index="0" speed="36.11" length="3.00" shape="53498.50,-4.80,70.00 53501.50,-4.80,70.00"/>
        <lane id=":C40_0_1" index="1" speed="36.11" length="3.00" shape="53498.50,-1.60,70.00 53501.50,-1.60,70.00"/>
    </edge>
    <edge id=":C40_2" function="internal">
        <lane id=":C40_2_0" index="0" speed="29.16" length="3.00" shape="53498.50,-8.00,70.00 53501.50,-8.00,70.00"/>
    </edge>
    <edge id=":C41_0" function="internal">
        <lane id=":C41_0_0" index="0" speed="36.11" length="8.00" shape="53896.00,-4.80,70.00 53904.00,-4.80,70.00"/>
        <lane id=":C41_0_1" index="1" speed="36.11" length="8.00" shape="53896.00,-1.60,70.00 53904.00,-1.60,70.00"/>
    </edge>
    <edge id=":C42_0" function="internal">
        <lane id=":C42_0_0" index="0" speed="36.11" length="0.10" shape="54500.00,-4.80,70.00 54500.00,-4.80,70.00"/>
        <lane id=":C42_0_1" index="1" speed="36.11" length="0.10" shape="54500.00,-1.60,70.00 54500.00,-1.60,70.00"/>
    </edge>
    <edge id=":C43_0" function="internal">
        <lane id=":C43_0_0" index="0" speed="36.11" length="0.10" shape="57000.00,-4.80,120.00 57000.00,-4.80,120.00"/>
        <lane id=":C43_0_1" index="1" speed="36.11" length="0.10" shape="57000.00,-1.60,120.00 57000.00,-1.60,120.00"/>
    </edge>
    <edge id=":C44_0" function="internal">
        <lane id=":C44_0_0" index="0" speed="36.11" length="8.27" shape="59696.00,-4.80,120.00 59698.46,-5.30,120.00 59700.00,-6.40,120.00 59701.54,-7.50,120.00 59704.00,-8.00,120.00"/>
        <lane id=":C44_0_1" index="1" speed="36.11" length="8.27" shape="59696.00,-4.80,120.00 59704.00,-4.80,120.00"/>
        <lane id=":C44_0_2" index="2" speed="36.11" length="8.27" shape="59696.00,-1.60,120.00 59704.00,-1.60,120.00"/>
    </edge>
    <edge id=":C45_0" function="internal">
        <lane id=":C45_0_0" index="0" speed="29.16" length="3.00" shape="59998.50,-8.00,120.00 60001.50,-8.00,120.00"/>
    </edge>
    <edge id=":C45_1" function="internal">
        <lane id=":C45_1_0" index="0" speed="36.11" length="3.00" shape="59998.50,-4.80,120.00 60001.50,-4.80,120.00"/>
        <lane id=":C45_1_1" index="1" speed="36.11" length="3.00" shape="59998.50,-1.60,120.00 60001.50,-1.60,120.00"/>
    </edge>
    <edge id=":C46_0" function="internal">
        <lane id=":C46_0_0" index="0" speed="36.11" length="0.10" shape="61000.00,-4.80,120.00 61000.00,-4.80,120.00"/>
        <lane id=":C46_0_1" index="1" speed="36.11" length="0.10" shape="61000.00,-1.60,120.00 61000.00,-1.60,120.00"/>
    </edge>
    <edge id=":C47_0" function="internal">
        <lane id=":C47_0_0" index="0" speed="36.11" length="0.10" shape="63000.00,-4.80,70.00 63000.00,-4.80,70.00"/>
        <lane id=":C47_0_1" index="1" speed="36.11" length="0.10" shape="63000.00,-1.60,70.00 63000.00,-1.60,70.00"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="36.11" length="0.10" shape="7500.00,-4.80,140.00 7500.00,-4.80,140.00"/>
        <lane id=":C5_0_1" index="1" speed="36.11" length="0.10" shape="7500.00,-1.60,140.00 7500.00,-1.60,140.00"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="36.11" length="0.10" shape="10000.00,-4.80,65.00 10000.00,-4.80,65.00"/>
        <lane id=":C6_0_1" index="1" speed="36.11" length="0.10" shape="10000.00,-1.60,65.00 10000.00,-1.60,65.00"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="36.11" length="8.27" shape="11696.00,-4.80,65.00 11698.46,-5.30,65.00 11700.00,-6.40,65.00 11701.54,-7.50,65.00 11704.00,-8.00,65.00"/>
        <lane id=":C7_0_1" index="1" speed="36.11" length="8.27" shape="11696.00,-4.80,65.00 11704.00,-4.80,65.00"/>
        <lane id=":C7_0_2" index="2" speed="36.11" length="8.27" shape="11696.00,-1.60,65.00 11704.00,-1.60,65.00"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="29.16" length="3.00" shape="11998.50,-8.00,65.00 12001.50,-8.00,65.00"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="36.11" length="3.00" shape="11998.50,-4.80,65.00 12001.50,-4.80,65.00"/>
        <lane id=":C8_1_1" index="1" speed="36.11" length="3.00" shape="11998.50,-1.60,65.00 12001.50,-1.60,65.00"/>
    </edge>
    <edge id=":C9_0" function="internal">
        <lane id=":C9_0_0" index="0" speed="36.11" length="0.10" shape="13000.00,-4.80,65.00 13000.00,-4.80,65.00"/>
        <lane id=":C9_0_1" index="1" speed="36.11" length="0.10" shape="13000.00,-1.60,65.00 13000.00,-1.60,65.00"/>
    </edge>

    <edge id="c0" from="C0" to="C1" priority="3">
        <lane id="c0_0" index="0" speed="36.11" length="2000.00" shape="0.00,-4.80,100.00 2000.00,-4.80,100.00"/>
        <lane id="c0_1" index="1" speed="36.11" length="2000.00" shape="0.00,-1.60,100.00 2000.00,-1.60,100.00"/>
    </edge>
    <edge id="c1" from="C1" to="C2" priority="3">
        <lane id="c1_0" index="0" speed="36.11" length="2000.40" shape="2000.00,-4.80,100.00 4000.00,-4.80,140.00"/>
        <lane id="c1_1" index="1" speed="36.11" length="2000.40" shape="2000.00,-1.60,100.00 4000.00,-1.60,140.00"/>
    </edge>
    <edge id="c10" from="C10" to="C11" priority="3">
        <lane id="c10_0" index="0" speed="36.11" length="1498.50" shape="16000.00,-4.80,155.00 17498.50,-4.80,155.00"/>
        <lane id="c10_1" index="1" speed="36.11" length="1498.50" shape="16000.00,-1.60,155.00 17498.50,-1.60,155.00"/>
    </edge>
    <edge id="c11" from="C11" to="C12" priority="3">
        <lane id="c11_0" index="0" speed="36.11" length="394.50" acceleration="1" shape="17501.50,-8.00,155.00 17896.00,-8.00,155.00"/>
        <lane id="c11_1" index="1" speed="36.11" length="394.50" shape="17501.50,-4.80,155.00 17896.00,-4.80,155.00"/>
        <lane id="c11_2" index="2" speed="36.11" length="394.50" shape="17501.50,-1.60,155.00 17896.00,-1.60,155.00"/>
    </edge>
    <edge id="c12" from="C12" to="C13" priority="3">
        <lane id="c12_0" index="0" speed="36.11" length="596.00" shape="17904.00,-4.80,155.00 18500.00,-4.80,155.00"/>
        <lane id="c12_1" index="1" speed="36.11" length="596.00" shape="17904.00,-1.60,155.00 18500.00,-1.60,155.00"/>
    </edge>
    <edge id="c13" from="C13" to="C14" priority="3">
        <lane id="c13_0" index="0" speed="36.11" length="1500.30" shape="18500.00,-4.80,155.00 20000.00,-4.80,125.00"/>
        <lane id="c13_1" index="1" speed="36.11" length="1500.30" shape="18500.00,-1.60,155.00 20000.00,-1.60,125.00"/>
    </edge>
    <edge id="c14" from="C14" to="C15" priority="3">
        <lane id="c14_0" index="0" speed="36.11" length="1000.05" shape="20000.00,-4.80,125.00 21000.00,-4.80,135.00"/>
        <lane id="c14_1" index="1" speed="36.11" length="1000.05" shape="20000.00,-1.60,125.00 21000.00,-1.60,135.00"/>
    </edge>
    <edge id="c15" from="C15" to="C16" priority="3">
        <lane id="c15_0" index="0" speed="36.11" length="2000.62" shape="21000.00,-4.80,135.00 23000.00,-4.80,85.00"/>
        <lane id="c15_1" index="1" speed="36.11" length="2000.62" shape="21000.00,-1.60,135.00 23000.00,-1.60,85.00"/>
    </edge>
    <edge id="c16" from="C16" to="C17" priority="3">
        <lane id="c16_0" index="0" speed="36.11" length="696.00" shape="23000.00,-4.80,85.00 23696.00,-4.80,85.00"/>
        <lane id="c16_1" index="1" speed="36.11" length="696.00" shape="23000.00,-1.60,85.00 23696.00,-1.60,85.00"/>
    </edge>
    <edge id="c17" from="C17" to="C18" priority="3">
        <lane id="c17_0" index="0" speed="36.11" length="294.50" shape="23704.00,-8.00,85.00 23998.50,-8.00,85.00"/>
        <lane id="c17_1" index="1" speed="36.11" length="294.50" shape="23704.00,-4.80,85.00 23998.50,-4.80,85.00"/>
        <lane id="c17_2" index="2" speed="36.11" length="294.50" shape="23704.00,-1.60,85.00 23998.50,-1.60,85.00"/>
    </edge>
    <edge id="c18" from="C18" to="C19" priority="3">
        <lane id="c18_0" index="0" speed="36.11" length="998.50" shape="24001.50,-4.80,85.00 25000.00,-4.80,85.00"/>
        <lane id="c18_1" index="1" speed="36.11" length="998.50" shape="24001.50,-1.60,85.00 25000.00,-1.60,85.00"/>
    </edge>
    <edge id="c19" from="C19" to="C20" priority="3">
        <lane id="c19_0" index="0" speed="36.11" length="2000.62" shape="25000.00,-4.80,85.00 27000.00,-4.80,135.00"/>
        <lane id="c19_1" index="1" speed="36.11" length="2000.62" shape="25000.00,-1.60,85.00 27000.00,-1.60,135.00"/>
    </edge>
    <edge id="c2" from="C2" to="C3" priority="3">
        <lane id="c2_0" index="0" speed="36.11" length="1998.50" shape="4000.00,-4.80,140.00 5998.50,-4.80,140.00"/>
        <lane id="c2_1" index="1" speed="36.11" length="1998.50" shape="4000.00,-1.60,140.00 5998.50,-1.60,140.00"/>
    </edge>
    <edge id="c20" from="C20" to="C21" priority="3">
        <lane id="c20_0" index="0" speed="36.11" length="1000.05" shape="27000.00,-4.80,135.00 28000.00,-4.80,125.00"/>
        <lane id="c20_1" index="1" speed="36.11" length="1000.05" shape="27000.00,-1.60,135.00 28000.00,-1.60,125.00"/>
    </edge>
    <edge id="c21" from="C21" to="C22" priority="3">
        <lane id="c21_0" index="0" speed="36.11" length="1498.50" shape="28000.00,-4.80,125.00 29498.50,-4.80,125.00"/>
        <lane id="c21_1" index="1" speed="36.11" length="1498.50" shape="28000.00,-1.60,125.00 29498.50,-1.60,125.00"/>
    </edge>
    <edge id="c22" from="C22" to="C23" priority="3">
        <lane id="c22_0" index="0" speed="36.11" length="394.50" acceleration="1" shape="29501.50,-8.00,125.00 29896.00,-8.00,125.00"/>
        <lane id="c22_1" index="1" speed="36.11" length="394.50" shape="29501.50,-4.80,125.00 29896.00,-4.80,125.00"/>
        <lane id="c22_2" index="2" speed="36.11" length="394.50" shape="29501.50,-1.60,125.00 29896.00,-1.60,125.00"/>
    </edge>
    <edge id="c23" from="C23" to="C24" priority="3">
        <lane id="c23_0" index="0" speed="36.11" length="596.00" shape="29904.00,-4.80,125.00 30500.00,-4.80,125.00"/>
        <lane id="c23_1" index="1" speed="36.11" length="596.00" shape="29904.00,-1.60,125.00 30500.00,-1.60,125.00"/>
    </edge>
    <edge id="c24" from="C24" to="C25" priority="3">
        <lane id="c24_0" index="0" speed="36.11" length="3001.35" shape="30500.00,-4.80,125.00 33500.00,-4.80,35.00"/>
        <lane id="c24_1" index="1" speed="36.11" length="3001.35" shape="30500.00,-1.60,125.00 33500.00,-1.60,35.00"/>
    </edge>
    <edge id="c25" from="C25" to="C26" priority="3">
        <lane id="c25_0" index="0" speed="36.11" length="2196.00" shape="33500.00,-4.80,35.00 35696.00,-4.80,35.00"/>
        <lane id="c25_1" index="1" speed="36.11" length="2196.00" shape="33500.00,-1.60,35.00 35696.00,-1.60,35.00"/>
    </edge>
    <edge id="c26" from="C26" to="C27" priority="3">
        <lane id="c26_0" index="0" speed="36.11" length="294.50" shape="35704.00,-8.00,35.00 35998.50,-8.00,35.00"/>
        <lane id="c26_1" index="1" speed="36.11" length="294.50" shape="35704.00,-4.80,35.00 35998.50,-4.80,35.00"/>
        <lane id="c26_2" index="2" speed="36.11" length="294.50" shape="35704.00,-1.60,35.00 35998.50,-1.60,35.00"/>
    </edge>
    <edge id="c27" from="C27" to="C28" priority="3">
        <lane id="c27_0" index="0" speed="36.11" length="998.50" shape="36001.50,-4.80,35.00 37000.00,-4.80,35.00"/>
        <lane id="c27_1" index="1" speed="36.11" length="998.50" shape="36001.50,-1.60,35.00 37000.00,-1.60,35.00"/>
    </edge>
    <edge id="c28" from="C28" to="C29" priority="3">
        <lane id="c28_0" index="0" speed="36.11" length="2000.90" shape="37000.00,-4.80,35.00 39000.00,-4.80,95.00"/>
        <lane id="c28_1" index="1" speed="36.11" length="2000.90" shape="37000.00,-1.60,35.00 39000.00,-1.60,95.00"/>
    </edge>
    <edge id="c29" from="C29" to="C30" priority="3">
        <lane id="c29_0" index="0" speed="36.11" length="1000.11" shape="39000.00,-4.80,95.00 40000.00,-4.80,110.00"/>
        <lane id="c29_1" index="1" speed="36.11" length="1000.11" shape="39000.00,-1.60,95.00 40000.00,-1.60,110.00"/>
    </edge>
    <edge id="c3" from="C3" to="C4" priority="3">
        <lane id="c3_0" index="0" speed="36.11" length="394.50" acceleration="1" shape="6001.50,-8.00,140.00 6396.00,-8.00,140.00"/>
        <lane id="c3_1" index="1" speed="36.11" length="394.50" shape="6001.50,-4.80,140.00 6396.00,-4.80,140.00"/>
        <lane id="c3_2" index="2" speed="36.11" length="394.50" shape="6001.50,-1.60,140.00 6396.00,-1.60,140.00"/>
    </edge>
    <edge id="c30" from="C30" to="C31" priority="3">
        <lane id="c30_0" index="0" speed="36.11" length="1498.50" shape="40000.00,-4.80,110.00 41498.50,-4.80,110.00"/>
        <lane id="c30_1" index="1" speed="36.11" length="1498.50" shape="40000.00,-1.60,110.00 41498.50,-1.60,110.00"/>
    </edge>
    <edge id="c31" from="C31" to="C32" priority="3">
        <lane id="c31_0" index="0" speed="36.11" length="394.50" acceleration="1" shape="41501.50,-8.00,110.00 41896.00,-8.00,110.00"/>
        <lane id="c31_1" index="1" speed="36.11" length="394.50" shape="41501.50,-4.80,110.00 41896.00,-4.80,110.00"/>
        <lane id="c31_2" index="2" speed="36.11" length="394.50" shape="41501.50,-1.60,110.00 41896.00,-1.60,110.00"/>
    </edge>
    <edge id="c32" from="C32" to="C33" priority="3">
        <lane id="c32_0" index="0" speed="36.11" length="596.00" shape="41904.00,-4.80,110.00 42500.00,-4.80,110.00"/>
        <lane id="c32_1" index="1" speed="36.11" length="596.00" shape="41904.00,-1.60,110.00 42500.00,-1.60,110.00"/>
    </edge>
    <edge id="c33" from="C33" to="C34" priority="3">
        <lane id="c33_0" index="0" speed="36.11" length="1500.30" shape="42500.00,-4.80,110.00 44000.00,-4.80,80.00"/>
        <lane id="c33_1" index="1" speed="36.11" length="1500.30" shape="42500.00,-1.60,110.00 44000.00,-1.60,80.00"/>
    </edge>
    <edge id="c34" from="C34" to="C35" priority="3">
        <lane id="c34_0" index="0" speed="36.11" length="2000.40" shape="44000.00,-4.80,80.00 46000.00,-4.80,120.00"/>
        <lane id="c34_1" index="1" speed="36.11" length="2000.40" shape="44000.00,-1.60,80.00 46000.00,-1.60,120.00"/>
    </edge>
    <edge id="c35" from="C35" to="C36" priority="3">
        <lane id="c35_0" index="0" speed="36.11" length="1696.00" shape="46000.00,-4.80,120.00 47696.00,-4.80,120.00"/>
        <lane id="c35_1" index="1" speed="36.11" length="1696.00" shape="46000.00,-1.60,120.00 47696.00,-1.60,120.00"/>
    </edge>
    <edge id="c36" from="C36" to="C37" priority="3">
        <lane id="c36_0" index="0" speed="36.11" length="294.50" shape="47704.00,-8.00,120.00 47998.50,-8.00,120.00"/>
        <lane id="c36_1" index="1" speed="36.11" length="294.50" shape="47704.00,-4.80,120.00 47998.50,-4.80,120.00"/>
        <lane id="c36_2" index="2" speed="36.11" length="294.50" shape="47704.00,-1.60,120.00 47998.50,-1.60,120.00"/>
    </edge>
    <edge id="c37" from="C37" to="C38" priority="3">
        <lane id="c37_0" index="0" speed="36.11" length="798.50" shape="48001.50,-4.80,120.00 48800.00,-4.80,120.00"/>
        <lane id="c37_1" index="1" speed="36.11" length="798.50" shape="48001.50,-1.60,120.00 48800.00,-1.60,120.00"/>
    </edge>
    <edge id="c38" from="C38" to="C39" priority="3">
        <lane id="c38_0" index="0" speed="36.11" length="2500.50" shape="48800.00,-4.80,120.00 51300.00,-4.80,70.00"/>
        <lane id="c38_1" index="1" speed="36.11" length="2500.50" shape="48800.00,-1.60,120.00 51300.00,-1.60,70.00"/>
    </edge>
    <edge id="c39" from="C39" to="C40" priority="3">
        <lane id="c39_0" index="0" speed="36.11" length="2198.50" shape="51300.00,-4.80,70.00 53498.50,-4.80,70.00"/>
        <lane id="c39_1" index="1" speed="36.11" length="2198.50" shape="51300.00,-1.60,70.00 53498.50,-1.60,70.00"/>
    </edge>
    <edge id="c4" from="C4" to="C5" priority="3">
        <lane id="c4_0" index="0" speed="36.11" length="1096.00" shape="6404.00,-4.80,140.00 7500.00,-4.80,140.00"/>
        <lane id="c4_1" index="1" speed="36.11" length="1096.00" shape="6404.00,-1.60,140.00 7500.00,-1.60,140.00"/>
    </edge>
    <edge id="c40" from="C40" to="C41" priority="3">
        <lane id="c40_0" index="0" speed="36.11" length="394.50" acceleration="1" shape="53501.50,-8.00,70.00 53896.00,-8.00,70.00"/>
        <lane id="c40_1" index="1" speed="36.11" length="394.50" shape="53501.50,-4.80,70.00 53896.00,-4.80,70.00"/>
        <lane id="c40_2" index="2" speed="36.11" length="394.50" shape="53501.50,-1.60,70.00 53896.00,-1.60,70.00"/>
    </edge>
    <edge id="c41" from="C41" to="C42" priority="3">
        <lane id="c41_0" index="0" speed="36.11" length="596.00" shape="53904.00,-4.80,70.00 54500.00,-4.80,70.00"/>
        <lane id="c41_1" index="1" speed="36.11" length="596.00" shape="53904.00,-1.60,70.00 54500.00,-1.60,70.00"/>
    </edge>
    <edge id="c42" from="C42" to="C43" priority="3">
        <lane id="c42_0" index="0" speed="36.11" length="2500.50" shape="54500.00,-4.80,70.00 57000.00,-4.80,120.00"/>
        <lane id="c42_1" index="1" speed="36.11" length="2500.50" shape="54500.00,-1.60,70.00 57000.00,-1.60,120.00"/>
    </edge>
    <edge id="c43" from="C43" to="C44" priority="3">
        <lane id="c43_0" index="0" speed="36.11" length="2696.00" shape="57000.00,-4.80,120.00 59696.00,-4.80,120.00"/>
        <lane id="c43_1" index="1" speed="36.11" length="2696.00" shape="57000.00,-1.60,120.00 59696.00,-1.60,120.00"/>
    </edge>
    <edge id="c44" from="C44" to="C45" priority="3">
        <lane id="c44_0" index="0" speed="36.11" length="294.50" shape="59704.00,-8.00,120.00 59998.50,-8.00,120.00"/>
        <lane id="c44_1" index="1" speed="36.11" length="294.50" shape="59704.00,-4.80,120.00 59998.50,-4.80,120.00"/>
        <lane id="c44_2" index="2" speed="36.11" length="294.50" shape="59704.00,-1.60,120.00 59998.50,-1.60,120.00"/>
    </edge>
    <edge id="c45" from="C45" to="C46" priority="3">
        <lane id="c45_0" index="0" speed="36.11" length="998.50" shape="60001.50,-4.80,120.00 61000.00,-4.80,120.00"/>
        <lane id="c45_1" index="1" speed="36.11" length="998.50" shape="60001.50,-1.60,120.00 61000.00,-1.60,120.00"/>
    </edge>
    <edge id="c46" from="C46" to="C47" priority="3">
        <lane id="c46_0" index="0" speed="36.11" length="2000.62" shape="61000.00,-4.80,120.00 63000.00,-4.80,70.00"/>
        <lane id="c46_1" index="1" speed="36.11" length="2000.62" shape="61000.00,-1.60,120.00 63000.00,-1.60,70.00"/>
    </edge>
    <edge id="c47" from="C47" to="C48" priority="3">
        <lane id="c47_0" index="0" speed="36.11" length="1000.00" shape="63000.00,-4.80,70.00 64000.00,-4.80,70.00"/>
        <lane id="c47_1" index="1" speed="36.11" length="1000.00" shape="63000.00,-1.60,70.00 64000.00,-1.60,70.00"/>
    </edge>
    <edge id="c5" from="C5" to="C6" priority="3">
        <lane id="c5_0" index="0" speed="36.11" length="2501.12" shape="7500.00,-4.80,140.00 10000.00,-4.80,65.00"/>
        <lane id="c5_1" index="1" speed="36.11" length="2501.12" shape="7500.00,-1.60,140.00 10000.00,-1.60,65.00"/>
    </edge>
    <edge id="c6" from="C6" to="C7" priority="3">
        <lane id="c6_0" index="0" speed="36.11" length="1696.00" shape="10000.00,-4.80,65.00 11696.00,-4.80,65.00"/>
        <lane id="c6_1" index="1" speed="36.11" length="1696.00" shape="10000.00,-1.60,65.00 11696.00,-1.60,65.00"/>
    </edge>
    <edge id="c7" from="C7" to="C8" priority="3">
        <lane id="c7_0" index="0" speed="36.11" length="294.50" shape="11704.00,-8.00,65.00 11998.50,-8.00,65.00"/>
        <lane id="c7_1" index="1" speed="36.11" length="294.50" shape="11704.00,-4.80,65.00 11998.50,-4.80,65.00"/>
        <lane id="c7_2" index="2" speed="36.11" length="294.50" shape="11704.00,-1.60,65.00 11998.50,-1.60,65.00"/>
    </edge>
    <edge id="c8" from="C8" to="C9" priority="3">
        <lane id="c8_0" index="0" speed="36.11" length="998.50" shape="12001.50,-4.80,65.00 13000.00,-4.80,65.00"/>
        <lane id="c8_1" index="1" speed="36.11" length="998.50" shape="12001.50,-1.60,65.00 13000.00,-1.60,65.00"/>
    </edge>
    <edge id="c9" from="C9" to="C10" priority="3">
        <lane id="c9_0" index="0" speed="36.11" length="3001.35" shape="13000.00,-4.80,65.00 16000.00,-4.80,155.00"/>
        <lane id="c9_1" index="1" speed="36.11" length="3001.35" shape="13000.00,-1.60,65.00 16000.00,-1.60,155.00"/>
    </edge>
    <edge id="r1" from="R1" to="C3" priority="2" shape="5500.00,-25.00,140.00 5900.00,-6.40,140.00 6000.00,-6.40,140.00">
        <lane id="r1_0" index="0" speed="22.22" length="498.86" shape="5500.07,-26.60,140.00 5900.04,-8.00,140.00 5998.50,-8.00,140.00"/>
    </edge>
    <edge id="r2" from="R2" to="C11" priority="2" shape="17000.00,-25.00,155.00 17400.00,-6.40,155.00 17500.00,-6.40,155.00">
        <lane id="r2_0" index="0" speed="22.22" length="498.86" shape="17000.07,-26.60,155.00 17400.04,-8.00,155.00 17498.50,-8.00,155.00"/>
    </edge>
    <edge id="r3" from="R3" to="C22" priority="2" shape="29000.00,-25.00,125.00 29400.00,-6.40,125.00 29500.00,-6.40,125.00">
        <lane id="r3_0" index="0" speed="22.22" length="498.86" shape="29000.07,-26.60,125.00 29400.04,-8.00,125.00 29498.50,-8.00,125.00"/>
    </edge>
    <edge id="r4" from="R4" to="C31" priority="2" shape="41000.00,-25.00,110.00 41400.00,-6.40,110.00 41500.00,-6.40,110.00">
        <lane id="r4_0" index="0" speed="22.22" length="498.86" shape="41000.07,-26.60,110.00 41400.04,-8.00,110.00 41498.50,-8.00,110.00"/>
    </edge>
    <edge id="r5" from="R5" to="C40" priority="2" shape="53000.00,-25.00,70.00 53400.00,-6.40,70.00 53500.00,-6.40,70.00">
        <lane id="r5_0" index="0" speed="22.22" length="498.86" shape="53000.07,-26.60,70.00 53400.04,-8.00,70.00 53498.50,-8.00,70.00"/>
    </edge>
    <edge id="x1" from="C8" to="X1" priority="2" shape="12000.00,-6.40,65.00 12100.00,-6.40,65.00 12500.00,-25.00,65.00">
        <lane id="x1_0" index="0" speed="22.22" length="498.86" shape="12001.50,-8.00,65.00 12099.96,-8.00,65.00 12499.93,-26.60,65.00"/>
    </edge>
    <edge id="x2" from="C18" to="X2" priority="2" shape="24000.00,-6.40,85.00 24100.00,-6.40,85.00 24500.00,-25.00,85.00">
        <lane id="x2_0" index="0" speed="22.22" length="498.86" shape="24001.50,-8.00,85.00 24099.96,-8.00,85.00 24499.93,-26.60,85.00"/>
    </edge>
    <edge id="x3" from="C27" to="X3" priority="2" shape="36000.00,-6.40,35.00 36100.00,-6.40,35.00 36500.00,-25.00,35.00">
        <lane id="x3_0" index="0" speed="22.22" length="498.86" shape="36001.50,-8.00,35.00 36099.96,-8.00,35.00 36499.93,-26.60,35.00"/>
    </edge>
    <edge id="x4" from="C37" to="X4" priority="2" shape="48000.00,-6.40,120.00 48100.00,-6.40,120.00 48500.00,-25.00,120.00">
        <lane id="x4_0" index="0" speed="22.22" length="498.86" shape="48001.50,-8.00,120.00 48099.96,-8.00,120.00 48499.93,-26.60,120.00"/>
    </edge>
    <edge id="x5" from="C45" to="X5" priority="2" shape="60000.00,-6.40,120.00 60100.00,-6.40,120.00 60500.00,-25.00,120.00">
        <lane id="x5_0" index="0" speed="22.22" length="498.86" shape="60001.50,-8.00,120.00 60099.96,-8.00,120.00 60499.93,-26.60,120.00"/>
    </edge>

    <junction id="C0" type="dead_end" x="0.00" y="0.00" z="100.00" incLanes="" intLanes="" shape="0.00,0.00,100.00 0.00,-6.40,100.00"/>
    <junction id="C1" type="priority" x="2000.00" y="0.00" z="100.00" incLanes="c0_0 c0_1" intLanes=":C1_0_0 :C1_0_1" shape="2000.00,0.00,100.00 2000.00,-6.40,100.00 2000.00,0.00,100.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C10" type="priority" x="16000.00" y="0.00" z="155.00" incLanes="c9_0 c9_1" intLanes=":C10_0_0 :C10_0_1" shape="16000.00,0.00,155.00 16000.00,-6.40,155.00 16000.00,0.00,155.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C11" type="priority" x="17500.00" y="0.00" z="155.00" incLanes="c10_0 c10_1 r2_0" intLanes=":C11_0_0 :C11_0_1 :C11_2_0" shape="17501.50,0.00,155.00 17501.50,-9.60,155.00 17498.50,-9.60,155.00 17498.50,0.00,155.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C12" type="priority" x="17900.00" y="0.00" z="155.00" incLanes="c11_0 c11_1 c11_2" intLanes=":C12_0_0 :C12_0_1" shape="17904.00,0.00,155.00 17904.00,-6.40,155.00 17900.97,-7.23,155.00 17899.03,-8.77,155.00 17897.79,-9.36,155.00 17896.00,-9.60,155.00 17896.00,0.00,155.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C13" type="priority" x="18500.00" y="0.00" z="155.00" incLanes="c12_0 c12_1" intLanes=":C13_0_0 :C13_0_1" shape="18500.00,0.00,155.00 18500.00,-6.40,155.00 18500.00,0.00,155.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C14" type="priority" x="20000.00" y="0.00" z="125.00" incLanes="c13_0 c13_1" intLanes=":C14_0_0 :C14_0_1" shape="20000.00,0.00,125.00 20000.00,-6.40,125.00 20000.00,0.00,125.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C15" type="priority" x="21000.00" y="0.00" z="135.00" incLanes="c14_0 c14_1" intLanes=":C15_0_0 :C15_0_1" shape="21000.00,0.00,135.00 21000.00,-6.40,135.00 21000.00,0.00,135.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C16" type="priority" x="23000.00" y="0.00" z="85.00" incLanes="c15_0 c15_1" intLanes=":C16_0_0 :C16_0_1" shape="23000.00,0.00,85.00 23000.00,-6.40,85.00 23000.00,0.00,85.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C17" type="priority" x="23700.00" y="0.00" z="85.00" incLanes="c16_0 c16_1" intLanes=":C17_0_0 :C17_0_1 :C17_0_2" shape="23704.00,0.00,85.00 23704.00,-9.60,85.00 23700.97,-8.77,85.00 23699.03,-7.23,85.00 23697.79,-6.64,85.00 23696.00,-6.40,85.00 23696.00,0.00,85.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C18" type="priority" x="24000.00" y="0.00" z="85.00" incLanes="c17_0 c17_1 c17_2" intLanes=":C18_0_0 :C18_1_0 :C18_1_1" shape="24001.50,0.00,85.00 24001.50,-9.60,85.00 23998.50,-9.60,85.00 23998.50,0.00,85.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C19" type="priority" x="25000.00" y="0.00" z="85.00" incLanes="c18_0 c18_1" intLanes=":C19_0_0 :C19_0_1" shape="25000.00,0.00,85.00 25000.00,-6.40,85.00 25000.00,0.00,85.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="4000.00" y="0.00" z="140.00" incLanes="c1_0 c1_1" intLanes=":C2_0_0 :C2_0_1" shape="4000.00,0.00,140.00 4000.00,-6.40,140.00 4000.00,0.00,140.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C20" type="priority" x="27000.00" y="0.00" z="135.00" incLanes="c19_0 c19_1" intLanes=":C20_0_0 :C20_0_1" shape="27000.00,0.00,135.00 27000.00,-6.40,135.00 27000.00,0.00,135.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C21" type="priority" x="28000.00" y="0.00" z="125.00" incLanes="c20_0 c20_1" intLanes=":C21_0_0 :C21_0_1" shape="28000.00,0.00,125.00 28000.00,-6.40,125.00 28000.00,0.00,125.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C22" type="priority" x="29500.00" y="0.00" z="125.00" incLanes="c21_0 c21_1 r3_0" intLanes=":C22_0_0 :C22_0_1 :C22_2_0" shape="29501.50,0.00,125.00 29501.50,-9.60,125.00 29498.50,-9.60,125.00 29498.50,0.00,125.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C23" type="priority" x="29900.00" y="0.00" z="125.00" incLanes="c22_0 c22_1 c22_2" intLanes=":C23_0_0 :C23_0_1" shape="29904.00,0.00,125.00 29904.00,-6.40,125.00 29900.97,-7.23,125.00 29899.03,-8.77,125.00 29897.79,-9.36,125.00 29896.00,-9.60,125.00 29896.00,0.00,125.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C24" type="priority" x="30500.00" y="0.00" z="125.00" incLanes="c23_0 c23_1" intLanes=":C24_0_0 :C24_0_1" shape="30500.00,0.00,125.00 30500.00,-6.40,125.00 30500.00,0.00,125.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C25" type="priority" x="33500.00" y="0.00" z="35.00" incLanes="c24_0 c24_1" intLanes=":C25_0_0 :C25_0_1" shape="33500.00,0.00,35.00 33500.00,-6.40,35.00 33500.00,0.00,35.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C26" type="priority" x="35700.00" y="0.00" z="35.00" incLanes="c25_0 c25_1" intLanes=":C26_0_0 :C26_0_1 :C26_0_2" shape="35704.00,0.00,35.00 35704.00,-9.60,35.00 35700.97,-8.77,35.00 35699.03,-7.23,35.00 35697.79,-6.64,35.00 35696.00,-6.40,35.00 35696.00,0.00,35.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C27" type="priority" x="36000.00" y="0.00" z="35.00" incLanes="c26_0 c26_1 c26_2" intLanes=":C27_0_0 :C27_1_0 :C27_1_1" shape="36001.50,0.00,35.00 36001.50,-9.60,35.00 35998.50,-9.60,35.00 35998.50,0.00,35.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C28" type="priority" x="37000.00" y="0.00" z="35.00" incLanes="c27_0 c27_1" intLanes=":C28_0_0 :C28_0_1" shape="37000.00,0.00,35.00 37000.00,-6.40,35.00 37000.00,0.00,35.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C29" type="priority" x="39000.00" y="0.00" z="95.00" incLanes="c28_0 c28_1" intLanes=":C29_0_0 :C29_0_1" shape="39000.00,0.00,95.00 39000.00,-6.40,95.00 39000.00,0.00,95.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="6000.00" y="0.00" z="140.00" incLanes="c2_0 c2_1 r1_0" intLanes=":C3_0_0 :C3_0_1 :C3_2_0" shape="6001.50,0.00,140.00 6001.50,-9.60,140.00 5998.50,-9.60,140.00 5998.50,0.00,140.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C30" type="priority" x="40000.00" y="0.00" z="110.00" incLanes="c29_0 c29_1" intLanes=":C30_0_0 :C30_0_1" shape="40000.00,0.00,110.00 40000.00,-6.40,110.00 40000.00,0.00,110.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C31" type="priority" x="41500.00" y="0.00" z="110.00" incLanes="c30_0 c30_1 r4_0" intLanes=":C31_0_0 :C31_0_1 :C31_2_0" shape="41501.50,0.00,110.00 41501.50,-9.60,110.00 41498.50,-9.60,110.00 41498.50,0.00,110.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C32" type="priority" x="41900.00" y="0.00" z="110.00" incLanes="c31_0 c31_1 c31_2" intLanes=":C32_0_0 :C32_0_1" shape="41904.00,0.00,110.00 41904.00,-6.40,110.00 41900.97,-7.23,110.00 41899.03,-8.77,110.00 41897.79,-9.36,110.00 41896.00,-9.60,110.00 41896.00,0.00,110.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C33" type="priority" x="42500.00" y="0.00" z="110.00" incLanes="c32_0 c32_1" intLanes=":C33_0_0 :C33_0_1" shape="42500.00,0.00,110.00 42500.00,-6.40,110.00 42500.00,0.00,110.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C34" type="priority" x="44000.00" y="0.00" z="80.00" incLanes="c33_0 c33_1" intLanes=":C34_0_0 :C34_0_1" shape="44000.00,0.00,80.00 44000.00,-6.40,80.00 44000.00,0.00,80.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C35" type="priority" x="46000.00" y="0.00" z="120.00" incLanes="c34_0 c34_1" intLanes=":C35_0_0 :C35_0_1" shape="46000.00,0.00,120.00 46000.00,-6.40,120.00 46000.00,0.00,120.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C36" type="priority" x="47700.00" y="0.00" z="120.00" incLanes="c35_0 c35_1" intLanes=":C36_0_0 :C36_0_1 :C36_0_2" shape="47704.00,0.00,120.00 47704.00,-9.60,120.00 47700.97,-8.77,120.00 47699.03,-7.23,120.00 47697.79,-6.64,120.00 47696.00,-6.40,120.00 47696.00,0.00,120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C37" type="priority" x="48000.00" y="0.00" z="120.00" incLanes="c36_0 c36_1 c36_2" intLanes=":C37_0_0 :C37_1_0 :C37_1_1" shape="48001.50,0.00,120.00 48001.50,-9.60,120.00 47998.50,-9.60,120.00 47998.50,0.00,120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C38" type="priority" x="48800.00" y="0.00" z="120.00" incLanes="c37_0 c37_1" intLanes=":C38_0_0 :C38_0_1" shape="48800.00,0.00,120.00 48800.00,-6.40,120.00 48800.00,0.00,120.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C39" type="priority" x="51300.00" y="0.00" z="70.00" incLanes="c38_0 c38_1" intLanes=":C39_0_0 :C39_0_1" shape="51300.00,0.00,70.00 51300.00,-6.40,70.00 51300.00,0.00,70.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="6400.00" y="0.00" z="140.00" incLanes="c3_0 c3_1 c3_2" intLanes=":C4_0_0 :C4_0_1" shape="6404.00,0.00,140.00 6404.00,-6.40,140.00 6400.97,-7.23,140.00 6399.03,-8.77,140.00 6397.79,-9.36,140.00 6396.00,-9.60,140.00 6396.00,0.00,140.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C40" type="priority" x="53500.00" y="0.00" z="70.00" incLanes="c39_0 c39_1 r5_0" intLanes=":C40_0_0 :C40_0_1 :C40_2_0" shape="53501.50,0.00,70.00 53501.50,-9.60,70.00 53498.50,-9.60,70.00 53498.50,0.00,70.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C41" type="priority" x="53900.00" y="0.00" z="70.00" incLanes="c40_0 c40_1 c40_2" intLanes=":C41_0_0 :C41_0_1" shape="53904.00,0.00,70.00 53904.00,-6.40,70.00 53900.97,-7.23,70.00 53899.03,-8.77,70.00 53897.79,-9.36,70.00 53896.00,-9.60,70.00 53896.00,0.00,70.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C42" type="priority" x="54500.00" y="0.00" z="70.00" incLanes="c41_0 c41_1" intLanes=":C42_0_0 :C42_0_1" shape="54500.00,0.00,70.00 54500.00,-6.40,70.00 54500.00,0.00,70.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C43" type="priority" x="57000.00" y="0.00" z="120.00" incLanes="c42_0 c42_1" intLanes=":C43_0_0 :C43_0_1" shape="57000.00,0.00,120.00 57000.00,-6.40,120.00 57000.00,0.00,120.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C44" type="priority" x="59700.00" y="0.00" z="120.00" incLanes="c43_0 c43_1" intLanes=":C44_0_0 :C44_0_1 :C44_0_2" shape="59704.00,0.00,120.00 59704.00,-9.60,120.00 59700.97,-8.77,120.00 59699.03,-7.23,120.00 59697.79,-6.64,120.00 59696.00,-6.40,120.00 59696.00,0.00,120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C45" type="priority" x="60000.00" y="0.00" z="120.00" incLanes="c44_0 c44_1 c44_2" intLanes=":C45_0_0 :C45_1_0 :C45_1_1" shape="60001.50,0.00,120.00 60001.50,-9.60,120.00 59998.50,-9.60,120.00 59998.50,0.00,120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C46" type="priority" x="61000.00" y="0.00" z="120.00" incLanes="c45_0 c45_1" intLanes=":C46_0_0 :C46_0_1" shape="61000.00,0.00,120.00 61000.00,-6.40,120.00 61000.00,0.00,120.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C47" type="priority" x="63000.00" y="0.00" z="70.00" incLanes="c46_0 c46_1" intLanes=":C47_0_0 :C47_0_1" shape="63000.00,0.00,70.00 63000.00,-6.40,70.00 63000.00,0.00,70.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C48" type="dead_end" x="64000.00" y="0.00" z="70.00" incLanes="c47_0 c47_1" intLanes="" shape="64000.00,-6.40,70.00 64000.00,0.00,70.00"/>
    <junction id="C5" type="priority" x="7500.00" y="0.00" z="140.00" incLanes="c4_0 c4_1" intLanes=":C5_0_0 :C5_0_1" shape="7500.00,0.00,140.00 7500.00,-6.40,140.00 7500.00,0.00,140.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="10000.00" y="0.00" z="65.00" incLanes="c5_0 c5_1" intLanes=":C6_0_0 :C6_0_1" shape="10000.00,0.00,65.00 10000.00,-6.40,65.00 10000.00,0.00,65.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C7" type="priority" x="11700.00" y="0.00" z="65.00" incLanes="c6_0 c6_1" intLanes=":C7_0_0 :C7_0_1 :C7_0_2" shape="11704.00,0.00,65.00 11704.00,-9.60,65.00 11700.97,-8.77,65.00 11699.03,-7.23,65.00 11697.79,-6.64,65.00 11696.00,-6.40,65.00 11696.00,0.00,65.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C8" type="priority" x="12000.00" y="0.00" z="65.00" incLanes="c7_0 c7_1 c7_2" intLanes=":C8_0_0 :C8_1_0 :C8_1_1" shape="12001.50,0.00,65.00 12001.50,-9.60,65.00 11998.50,-9.60,65.00 11998.50,0.00,65.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C9" type="priority" x="13000.00" y="0.00" z="65.00" incLanes="c8_0 c8_1" intLanes=":C9_0_0 :C9_0_1" shape="13000.00,0.00,65.00 13000.00,-6.40,65.00 13000.00,0.00,65.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="R1" type="dead_end" x="5500.00" y="-25.00" z="140.00" incLanes="" intLanes="" shape="5500.00,-25.00,140.00 5500.15,-28.20,140.00"/>
    <junction id="R2" type="dead_end" x="17000.00" y="-25.00" z="155.00" incLanes="" intLanes="" shape="17000.00,-25.00,155.00 17000.15,-28.20,155.00"/>
    <junction id="R3" type="dead_end" x="29000.00" y="-25.00" z="125.00" incLanes="" intLanes="" shape="29000.00,-25.00,125.00 29000.15,-28.20,125.00"/>
    <junction id="R4" type="dead_end" x="41000.00" y="-25.00" z="110.00" incLanes="" intLanes="" shape="41000.00,-25.00,110.00 41000.15,-28.20,110.00"/>
    <junction id="R5" type="dead_end" x="53000.00" y="-25.00" z="70.00" incLanes="" intLanes="" shape="53000.00,-25.00,70.00 53000.15,-28.20,70.00"/>
    <junction id="X1" type="dead_end" x="12500.00" y="-25.00" z="65.00" incLanes="x1_0" intLanes="" shape="12499.85,-28.20,65.00 12500.00,-25.00,65.00"/>
    <junction id="X2" type="dead_end" x="24500.00" y="-25.00" z="85.00" incLanes="x2_0" intLanes="" shape="24499.85,-28.20,85.00 24500.00,-25.00,85.00"/>
    <junction id="X3" type="dead_end" x="36500.00" y="-25.00" z="35.00" incLanes="x3_0" intLanes="" shape="36499.85,-28.20,35.00 36500.00,-25.00,35.00"/>
    <junction id="X4" type="dead_end" x="48500.00" y="-25.00" z="120.00" incLanes="x4_0" intLanes="" shape="48499.85,-28.20,120.00 48500.00,-25.00,120.00"/>
    <junction id="X5" type="dead_end" x="60500.00" y="-25.00" z="120.00" incLanes="x5_0" intLanes="" shape="60499.85,-28.20,120.00 60500.00,-25.00,120.00"/>

    <connection from="c0" to="c1" fromLane="0" toLane="0" via=":C1_0_0" dir="s" state="M"/>
    <connection from="c0" to="c1" fromLane="1" toLane="1" via=":C1_0_1" dir="s" state="M"/>
    <connection from="c1" to="c2" fromLane="0" toLane="0" via=":C2_0_0" dir="s" state="M"/>
    <connection from="c1" to="c2" fromLane="1" toLane="1" via=":C2_0_1" dir="s" state="M"/>
    <connection from="c10" to="c11" fromLane="0" toLane="1" via=":C11_0_0" dir="s" state="M"/>
    <connection from="c10" to="c11" fromLane="1" toLane="2" via=":C11_0_1" dir="s" state="M"/>
    <connection from="c11" to="c12" fromLane="1" toLane="0" via=":C12_0_0" dir="s" state="M"/>
    <connection from="c11" to="c12" fromLane="2" toLane="1" via=":C12_0_1" dir="s" state="M"/>
    <connection from="c12" to="c13" fromLane="0" toLane="0" via=":C13_0_0" dir="s" state="M"/>
    <connection from="c12" to="c13" fromLane="1" toLane="1" via=":C13_0_1" dir="s" state="M"/>
    <connection from="c13" to="c14" fromLane="0" toLane="0" via=":C14_0_0" dir="s" state="M"/>
    <connection from="c13" to="c14" fromLane="1" toLane="1" via=":C14_0_1" dir="s" state="M"/>
    <connection from="c14" to="c15" fromLane="0" toLane="0" via=":C15_0_0" dir="s" state="M"/>
    <connection from="c14" to="c15" fromLane="1" toLane="1" via=":C15_0_1" dir="s" state="M"/>
    <connection from="c15" to="c16" fromLane="0" toLane="0" via=":C16_0_0" dir="s" state="M"/>
    <connection from="c15" to="c16" fromLane="1" toLane="1" via=":C16_0_1" dir="s" state="M"/>
    <connection from="c16" to="c17" fromLane="0" toLane="0" via=":C17_0_0" dir="s" state="M"/>
    <connection from="c16" to="c17" fromLane="0" toLane="1" via=":C17_0_1" dir="s" state="M"/>
    <connection from="c16" to="c17" fromLane="1" toLane="2" via=":C17_0_2" dir="s" state="M"/>
    <connection from="c17" to="x2" fromLane="0" toLane="0" via=":C18_0_0" dir="s" state="M"/>
    <connection from="c17" to="c18" fromLane="1" toLane="0" via=":C18_1_0" dir="s" state="M"/>
    <connection from="c17" to="c18" fromLane="2" toLane="1" via=":C18_1_1" dir="s" state="M"/>
    <connection from="c18" to="c19" fromLane="0" toLane="0" via=":C19_0_0" dir="s" state="M"/>
    <connection from="c18" to="c19" fromLane="1" toLane="1" via=":C19_0_1" dir="s" state="M"/>
    <connection from="c19" to="c20" fromLane="0" toLane="0" via=":C20_0_0" dir="s" state="M"/>
    <connection from="c19" to="c20" fromLane="1" toLane="1" via=":C20_0_1" dir="s" state="M"/>
    <connection from="c2" to="c3" fromLane="0" toLane="1" via=":C3_0_0" dir="s" state="M"/>
    <connection from="c2" to="c3" fromLane="1" toLane="2" via=":C3_0_1" dir="s" state="M"/>
    <connection from="c20" to="c21" fromLane="0" toLane="0" via=":C21_0_0" dir="s" state="M"/>
    <connection from="c20" to="c21" fromLane="1" toLane="1" via=":C21_0_1" dir="s" state="M"/>
    <connection from="c21" to="c22" fromLane="0" toLane="1" via=":C22_0_0" dir="s" state="M"/>
    <connection from="c21" to="c22" fromLane="1" toLane="2" via=":C22_0_1" dir="s" state="M"/>
    <connection from="c22" to="c23" fromLane="1" toLane="0" via=":C23_0_0" dir="s" state="M"/>
    <connection from="c22" to="c23" fromLane="2" toLane="1" via=":C23_0_1" dir="s" state="M"/>
    <connection from="c23" to="c24" fromLane="0" toLane="0" via=":C24_0_0" dir="s" state="M"/>
    <connection from="c23" to="c24" fromLane="1" toLane="1" via=":C24_0_1" dir="s" state="M"/>
    <connection from="c24" to="c25" fromLane="0" toLane="0" via=":C25_0_0" dir="s" state="M"/>
    <connection from="c24" to="c25" fromLane="1" toLane="1" via=":C25_0_1" dir="s" state="M"/>
    <connection from="c25" to="c26" fromLane="0" toLane="0" via=":C26_0_0" dir="s" state="M"/>
    <connection from="c25" to="c26" fromLane="0" toLane="1" via=":C26_0_1" dir="s" state="M"/>
    <connection from="c25" to="c26" fromLane="1" toLane="2" via=":C26_0_2" dir="s" state="M"/>
    <connection from="c26" to="x3" fromLane="0" toLane="0" via=":C27_0_0" dir="s" state="M"/>
    <connection from="c26" to="c27" fromLane="1" toLane="0" via=":C27_1_0" dir="s" state="M"/>
    <connection from="c26" to="c27" fromLane="2" toLane="1" via=":C27_1_1" dir="s" state="M"/>
    <connection from="c27" to="c28" fromLane="0" toLane="0" via=":C28_0_0" dir="s" state="M"/>
    <connection from="c27" to="c28" fromLane="1" toLane="1" via=":C28_0_1" dir="s" state="M"/>
    <connection from="c28" to="c29" fromLane="0" toLane="0" via=":C29_0_0" dir="s" state="M"/>
    <connection from="c28" to="c29" fromLane="1" toLane="1" via=":C29_0_1" dir="s" state="M"/>
    <connection from="c29" to="c30" fromLane="0" toLane="0" via=":C30_0_0" dir="s" state="M"/>
    <connection from="c29" to="c30" fromLane="1" toLane="1" via=":C30_0_1" dir="s" state="M"/>
    <connection from="c3" to="c4" fromLane="1" toLane="0" via=":C4_0_0" dir="s" state="M"/>
    <connection from="c3" to="c4" fromLane="2" toLane="1" via=":C4_0_1" dir="s" state="M"/>
    <connection from="c30" to="c31" fromLane="0" toLane="1" via=":C31_0_0" dir="s" state="M"/>
    <connection from="c30" to="c31" fromLane="1" toLane="2" via=":C31_0_1" dir="s" state="M"/>
    <connection from="c31" to="c32" fromLane="1" toLane="0" via=":C32_0_0" dir="s" state="M"/>
    <connection from="c31" to="c32" fromLane="2" toLane="1" via=":C32_0_1" dir="s" state="M"/>
    <connection from="c32" to="c33" fromLane="0" toLane="0" via=":C33_0_0" dir="s" state="M"/>
    <connection from="c32" to="c33" fromLane="1" toLane="1" via=":C33_0_1" dir="s" state="M"/>
    <connection from="c33" to="c34" fromLane="0" toLane="0" via=":C34_0_0" dir="s" state="M"/>
    <connection from="c33" to="c34" fromLane="1" toLane="1" via=":C34_0_1" dir="s" state="M"/>
    <connection from="c34" to="c35" fromLane="0" toLane="0" via=":C35_0_0" dir="s" state="M"/>
    <connection from="c34" to="c35" fromLane="1" toLane="1" via=":C35_0_1" dir="s" state="M"/>
    <connection from="c35" to="c36" fromLane="0" toLane="0" via=":C36_0_0" dir="s" state="M"/>
    <connection from="c35" to="c36" fromLane="0" toLane="1" via=":C36_0_1" dir="s" state="M"/>
    <connection from="c35" to="c36" fromLane="1" toLane="2" via=":C36_0_2" dir="s" state="M"/>
    <connection from="c36" to="x4" fromLane="0" toLane="0" via=":C37_0_0" dir="s" state="M"/>
    <connection from="c36" to="c37" fromLane="1" toLane="0" via=":C37_1_0" dir="s" state="M"/>
    <connection from="c36" to="c37" fromLane="2" toLane="1" via=":C37_1_1" dir="s" state="M"/>
    <connection from="c37" to="c38" fromLane="0" toLane="0" via=":C38_0_0" dir="s" state="M"/>
    <connection from="c37" to="c38" fromLane="1" toLane="1" via=":C38_0_1" dir="s" state="M"/>
    <connection from="c38" to="c39" fromLane="0" toLane="0" via=":C39_0_0" dir="s" state="M"/>
    <connection from="c38" to="c39" fromLane="1" toLane="1" via=":C39_0_1" dir="s" state="M"/>
    <connection from="c39" to="c40" fromLane="0" toLane="1" via=":C40_0_0" dir="s" state="M"/>
    <connection from="c39" to="c40" fromLane="1" toLane="2" via=":C40_0_1" dir="s" state="M"/>
    <connection from="c4" to="c5" fromLane="0" toLane="0" via=":C5_0_0" dir="s" state="M"/>
    <connection from="c4" to="c5" fromLane="1" toLane="1" via=":C5_0_1" dir="s" state="M"/>
    <connection from="c40" to="c41" fromLane="1" toLane="0" via=":C41_0_0" dir="s" state="M"/>
    <connection from="c40" to="c41" fromLane="2" toLane="1" via=":C41_0_1" dir="s" state="M"/>
    <connection from="c41" to="c42" fromLane="0" toLane="0" via=":C42_0_0" dir="s" state="M"/>
    <connection from="c41" to="c42" fromLane="1" toLane="1" via=":C42_0_1" dir="s" state="M"/>
    <connection from="c42" to="c43" fromLane="0" toLane="0" via=":C43_0_0" dir="s" state="M"/>
    <connection from="c42" to="c43" fromLane="1" toLane="1" via=":C43_0_1" dir="s" state="M"/>
    <connection from="c43" to="c44" fromLane="0" toLane="0" via=":C44_0_0" dir="s" state="M"/>
    <connection from="c43" to="c44" fromLane="0" toLane="1" via=":C44_0_1" dir="s" state="M"/>
    <connection from="c43" to="c44" fromLane="1" toLane="2" via=":C44_0_2" dir="s" state="M"/>
    <connection from="c44" to="x5" fromLane="0" toLane="0" via=":C45_0_0" dir="s" state="M"/>
    <connection from="c44" to="c45" fromLane="1" toLane="0" via=":C45_1_0" dir="s" state="M"/>
    <connection from="c44" to="c45" fromLane="2" toLane="1" via=":C45_1_1" dir="s" state="M"/>
    <connection from="c45" to="c46" fromLane="0" toLane="0" via=":C46_0_0" dir="s" state="M"/>
    <connection from="c45" to="c46" fromLane="1" toLane="1" via=":C46_0_1" dir="s" state="M"/>
    <connection from="c46" to="c47" fromLane="0" toLane="0" via=":C47_0_0" dir="s" state="M"/>
    <connection from="c46" to="c47" fromLane="1" toLane="1" via=":C47_0_1" dir="s" state="M"/>
    <connection from="c5" to="c6" fromLane="0" toLane="0" via=":C6_0_0" dir="s" state="M"/>
    <connection from="c5" to="c6" fromLane="1" toLane="1" via=":C6_0_1" dir="s" state="M"/>
    <connection from="c6" to="c7" fromLane="0" toLane="0" via=":C7_0_0" dir="s" state="M"/>
    <connection from="c6" to="c7" fromLane="0" toLane="1" via=":C7_0_1" dir="s" state="M"/>
    <connection from="c6" to="c7" fromLane="1" toLane="2" via=":C7_0_2" dir="s" state="M"/>
    <connection from="c7" to="x1" fromLane="0" toLane="0" via=":C8_0_0" dir="s" state="M"/>
    <connection from="c7" to="c8" fromLane="1" toLane="0" via=":C8_1_0" dir="s" state="M"/>
    <connection from="c7" to="c8" fromLane="2" toLane="1" via=":C8_1_1" dir="s" state="M"/>
    <connection from="c8" to="c9" fromLane="0" toLane="0" via=":C9_0_0" dir="s" state="M"/>
    <connection from="c8" to="c9" fromLane="1" toLane="1" via=":C9_0_1" dir="s" state="M"/>
    <connection from="c9" to="c10" fromLane="0" toLane="0" via=":C10_0_0" dir="s" state="M"/>
    <connection from="c9" to="c10" fromLane="1" toLane="1" via=":C10_0_1" dir="s" state="M"/>
    <connection from="r1" to="c3" fromLane="0" toLane="0" via=":C3_2_0" dir="s" state="M"/>
    <connection from="r2" to="c11" fromLane="0" toLane="0" via=":C11_2_0" dir="s" state="M"/>
    <connection from="r3" to="c22" fromLane="0" toLane="0" via=":C22_2_0" dir="s" state="M"/>
    <connection from="r4" to="c31" fromLane="0" toLane="0" via=":C31_2_0" dir="s" state="M"/>
    <connection from="r5" to="c40" fromLane="0" toLane="0" via=":C40_2_0" dir="s" state="M"/>

    <connection from=":C1_0" to="c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_0" to="c1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C10_0" to="c10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C10_0" to="c10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C11_0" to="c11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C11_0" to="c11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C11_2" to="c11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C12_0" to="c12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C12_0" to="c12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C13_0" to="c13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C13_0" to="c13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C14_0" to="c14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C14_0" to="c14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C15_0" to="c15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C15_0" to="c15" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C16_0" to="c16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C16_0" to="c16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C17_0" to="c17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C17_0" to="c17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C17_0" to="c17" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C18_0" to="x2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C18_1" to="c18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C18_1" to="c18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C19_0" to="c19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C19_0" to="c19" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_0" to="c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_0" to="c2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C20_0" to="c20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C20_0" to="c20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C21_0" to="c21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C21_0" to="c21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C22_0" to="c22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C22_0" to="c22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C22_2" to="c22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C23_0" to="c23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C23_0" to="c23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C24_0" to="c24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C24_0" to="c24" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C25_0" to="c25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C25_0" to="c25" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C26_0" to="c26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C26_0" to="c26" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C26_0" to="c26" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C27_0" to="x3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C27_1" to="c27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C27_1" to="c27" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C28_0" to="c28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C28_0" to="c28" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C29_0" to="c29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C29_0" to="c29" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_0" to="c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_0" to="c3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_2" to="c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C30_0" to="c30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C30_0" to="c30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C31_0" to="c31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C31_0" to="c31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C31_2" to="c31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C32_0" to="c32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C32_0" to="c32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C33_0" to="c33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C33_0" to="c33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C34_0" to="c34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C34_0" to="c34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C35_0" to="c35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C35_0" to="c35" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C36_0" to="c36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C36_0" to="c36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C36_0" to="c36" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C37_0" to="x4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C37_1" to="c37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C37_1" to="c37" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C38_0" to="c38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C38_0" to="c38" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C39_0" to="c39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C39_0" to="c39" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_0" to="c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_0" to="c4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C40_0" to="c40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C40_0" to="c40" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C40_2" to="c40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C41_0" to="c41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C41_0" to="c41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C42_0" to="c42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C42_0" to="c42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C43_0" to="c43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C43_0" to="c43" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C44_0" to="c44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C44_0" to="c44" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C44_0" to="c44" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C45_0" to="x5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C45_1" to="c45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C45_1" to="c45" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C46_0" to="c46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C46_0" to="c46" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C47_0" to="c47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C47_0" to="c47" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_0" to="c5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_0" to="c5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_0" to="c6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_0" to="c6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_0" to="c7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_0" to="c7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_0" to="c7" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C8_0" to="x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_1" to="c8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_1" to="c8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C9_0" to="c9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_0" to="c9" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
