<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ship" length="25" minGap="176.4" maxSpeed="4.3" speedFactor="1" speedDev="0"/>
    <route id="r" edges="E"/>
    <flow id="f0" type="ship" route="r" begin="0" end="7200" period="1" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="f1" type="ship" route="r" begin="0" end="7200" period="1" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="f2" type="ship" route="r" begin="0" end="7200" period="1" departLane="2" departSpeed="max" departPos="base"/>
    <flow id="f3" type="ship" route="r" begin="0" end="7200" period="1" departLane="3" departSpeed="max" departPos="base"/>
    <flow id="f4" type="ship" route="r" begin="0" end="7200" period="1" departLane="4" departSpeed="max" departPos="base"/>
    <flow id="f5" type="ship" route="r" begin="0" end="7200" period="1" departLane="5" departSpeed="max" departPos="base"/>
    <flow id="f6" type="ship" route="r" begin="0" end="7200" period="1" departLane="6" departSpeed="max" departPos="base"/>
    <flow id="f7" type="ship" route="r" begin="0" end="7200" period="1" departLane="7" departSpeed="max" departPos="base"/>
    <flow id="f8" type="ship" route="r" begin="0" end="7200" period="1" departLane="8" departSpeed="max" departPos="base"/>
</routes>
