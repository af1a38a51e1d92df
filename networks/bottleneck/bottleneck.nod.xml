<nodes>
    <node id="n0" x="0.000" y="0.000" type="priority"/>
    <node id="n1" x="100.000" y="0.000" type="priority"/>
    <node id="n2" x="410.000" y="0.000" type="priority"/>
    <node id="n3" x="550.000" y="0.000" type="zipper"/>
    <node id="n4" x="830.000" y="0.000" type="zipper"/>
    <node id="n5" x="985.000" y="0.000" type="priority"/>
</nodes>
