<root BTCPP_format="4">
  <BehaviorTree ID="T">
    <Sequence>
      <Delay delay_msec="nan"><AlwaysSuccess/></Delay>
      <Timeout msec="NAN"><AlwaysSuccess/></Timeout>
      <Sleep msec="-nan"/>
    </Sequence>
  </BehaviorTree>
</root>
