<nodes>
    <node id="inflow_highway" x="-100.000" y="0.000" type="priority"/>
    <node id="left" x="0.000" y="0.000" type="priority"/>
    <node id="center" x="500.000" y="0.000" type="priority"/>
    <node id="right" x="600.000" y="0.000" type="priority"/>
    <node id="inflow_merge" x="358.579" y="-141.421" type="priority"/>
    <node id="bottom" x="429.289" y="-70.711" type="priority"/>
</nodes>
