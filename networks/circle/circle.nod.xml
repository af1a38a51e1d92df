<nodes>
    <node id="n0" x="41.380" y="0.000" type="priority"/>
    <node id="n1" x="0.000" y="41.380" type="priority"/>
    <node id="n2" x="-41.380" y="0.000" type="priority"/>
    <node id="n3" x="-0.000" y="-41.380" type="priority"/>
</nodes>
