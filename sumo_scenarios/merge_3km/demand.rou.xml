<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand for sumo_scenarios/merge_3km (hand-written, see README.md).
     Background classes private / delivery / trailer cannot use lane 0 (platoon lane) nor
     does the ramp allow passenger / truck. Flows are regular (period); randomness comes
     from speedFactor and Krauss sigma, reproducible with SUMO's seed. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bg_car" vClass="private" guiShape="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="50.0" speedFactor="normc(1.00,0.10,0.75,1.25)" sigma="0.5" color="0.6,0.6,0.9"/>
    <vType id="bg_van" vClass="delivery" guiShape="delivery" length="6.5" width="2.0" minGap="2.5" accel="2.0" decel="4.0" emergencyDecel="7.0" maxSpeed="40.0" desiredMaxSpeed="33.3" speedFactor="normc(1.00,0.08,0.80,1.15)" sigma="0.5" color="0.9,0.9,0.6"/>
    <vType id="bg_trailer" vClass="trailer" guiShape="truck/semitrailer" length="16.5" width="2.55" minGap="3.0" accel="1.0" decel="4.0" emergencyDecel="7.0" maxSpeed="27.8" desiredMaxSpeed="25.0" speedFactor="normc(1.00,0.05,0.90,1.10)" sigma="0.5" color="0.7,0.4,0.3"/>

    <!-- route for the platoon (HDV + trucks, lane 0 all the way; 3000.5 m incl. internal lanes) -->
    <route id="platoon_route" edges="m0 m1 m2 m3 m4 m5"/>
    <!-- background routes -->
    <route id="bg_main" edges="m0 m1 m2 m3 m4 m5"/>
    <route id="bg_ramp" edges="ramp m3 m4 m5"/>

    <flow id="main_car"     type="bg_car"     route="bg_main" begin="0.00"  end="3600" period="4.0"  departLane="free" departPos="base" departSpeed="max" insertionChecks="all"/>
    <flow id="ramp_car"     type="bg_car"     route="bg_ramp" begin="0.50"  end="3600" period="14.4" departLane="0"    departPos="base" departSpeed="max" insertionChecks="all"/>
    <flow id="main_van"     type="bg_van"     route="bg_main" begin="1.33"  end="3600" period="24.0" departLane="free" departPos="base" departSpeed="max" insertionChecks="all"/>
    <flow id="main_trailer" type="bg_trailer" route="bg_main" begin="2.67"  end="3600" period="24.0" departLane="free" departPos="base" departSpeed="max" insertionChecks="all"/>
    <flow id="ramp_trailer" type="bg_trailer" route="bg_ramp" begin="7.70"  end="3600" period="72.0" departLane="0"    departPos="base" departSpeed="max" insertionChecks="all"/>
</routes>
