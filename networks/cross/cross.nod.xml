<nodes>
    <node id="centre" x="0.000" y="0.000" type="priority"/>
    <node id="right" x="30.000" y="0.000" type="priority"/>
    <node id="top" x="0.000" y="30.000" type="priority"/>
    <node id="left" x="-30.000" y="0.000" type="priority"/>
    <node id="bottom" x="0.000" y="-30.000" type="priority"/>
</nodes>
