<nodes>
    <node id="a" x="0.000" y="-15.000" type="priority"/>
    <node id="b" x="7.500" y="12.990" type="priority"/>
    <node id="c" x="-7.500" y="12.990" type="priority"/>
    <node id="d" x="-15.000" y="0.000" type="priority"/>
    <node id="e" x="0.000" y="30.000" type="priority"/>
    <node id="f" x="0.000" y="85.000" type="priority"/>
    <node id="g" x="-30.000" y="-16.500" type="priority"/>
    <node id="h" x="-85.000" y="-18.000" type="priority"/>
</nodes>
