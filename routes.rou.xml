<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 09:25:06.152463 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/pytest-of-root/pytest-92/test_from_an_osm_extract_to_a_0/map.net.xml"/>
    <output-trip-file value="/tmp/pytest-of-root/pytest-92/test_from_an_osm_extract_to_a_0/trips.rou.xml"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="10"/>
    <seed value="1"/>
    <end value="120.0"/>
    <period value="2.0"/>
</configuration>
-->

<!-- generated on 2026-12-14T09:25:06.131999+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/pytest-of-root/pytest-92/test_from_an_osm_extract_to_a_0/map.net.xml"/>
        <route-files value="/tmp/pytest-of-root/pytest-92/test_from_an_osm_extract_to_a_0/trips.rou.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="passenger" vClass="passenger"/>
    <vehicle id="0" type="passenger" depart="0.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="1" type="passenger" depart="2.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="2" type="passenger" depart="4.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="3" type="passenger" depart="6.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="4" type="passenger" depart="8.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11"/>
    </vehicle>
    <vehicle id="5" type="passenger" depart="10.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="6" type="passenger" depart="12.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11"/>
    </vehicle>
    <vehicle id="7" type="passenger" depart="14.00" departLane="best" departSpeed="max">
        <route edges="11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="8" type="passenger" depart="16.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="9" type="passenger" depart="18.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11"/>
    </vehicle>
    <vehicle id="10" type="passenger" depart="20.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="11" type="passenger" depart="22.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="12" type="passenger" depart="24.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="13" type="passenger" depart="26.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="14" type="passenger" depart="28.00" departLane="best" departSpeed="max">
        <route edges="11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="15" type="passenger" depart="30.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="16" type="passenger" depart="32.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="17" type="passenger" depart="34.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11"/>
    </vehicle>
    <vehicle id="18" type="passenger" depart="36.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="19" type="passenger" depart="38.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="20" type="passenger" depart="40.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="21" type="passenger" depart="42.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="22" type="passenger" depart="44.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="23" type="passenger" depart="46.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="24" type="passenger" depart="48.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="25" type="passenger" depart="50.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="26" type="passenger" depart="52.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="27" type="passenger" depart="54.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="28" type="passenger" depart="56.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="29" type="passenger" depart="58.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="30" type="passenger" depart="60.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="31" type="passenger" depart="62.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="32" type="passenger" depart="64.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="33" type="passenger" depart="66.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="34" type="passenger" depart="68.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="35" type="passenger" depart="70.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="36" type="passenger" depart="72.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="37" type="passenger" depart="74.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="38" type="passenger" depart="76.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="39" type="passenger" depart="78.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="40" type="passenger" depart="80.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="41" type="passenger" depart="82.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="42" type="passenger" depart="84.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="43" type="passenger" depart="86.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="44" type="passenger" depart="88.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11"/>
    </vehicle>
    <vehicle id="45" type="passenger" depart="90.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="46" type="passenger" depart="92.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="47" type="passenger" depart="94.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="48" type="passenger" depart="96.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="49" type="passenger" depart="98.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="50" type="passenger" depart="100.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="51" type="passenger" depart="102.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="52" type="passenger" depart="104.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="53" type="passenger" depart="106.00" departLane="best" departSpeed="max">
        <route edges="11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="54" type="passenger" depart="108.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="55" type="passenger" depart="110.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 12"/>
    </vehicle>
    <vehicle id="56" type="passenger" depart="112.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="57" type="passenger" depart="114.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="58" type="passenger" depart="116.00" departLane="best" departSpeed="max">
        <route edges="20 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
    <vehicle id="59" type="passenger" depart="118.00" departLane="best" departSpeed="max">
        <route edges="10 11-AddedOnRampEdge 11 11-AddedOffRampEdge 30"/>
    </vehicle>
</routes>
