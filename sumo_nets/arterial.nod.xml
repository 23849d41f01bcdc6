<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.2 km east-west arterial with two signalised crossings (plain netconvert input). -->
<nodes>
    <node id="W"  x="0"    y="0"    type="priority"/>
    <node id="J1" x="500"  y="0"    type="traffic_light"/>
    <node id="J2" x="900"  y="0"    type="traffic_light"/>
    <node id="E"  x="1200" y="0"    type="priority"/>
    <node id="N1" x="500"  y="250"  type="priority"/>
    <node id="S1" x="500"  y="-250" type="priority"/>
    <node id="N2" x="900"  y="250"  type="priority"/>
    <node id="S2" x="900"  y="-250" type="priority"/>
</nodes>
