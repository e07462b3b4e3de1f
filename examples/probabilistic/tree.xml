<root BTCPP_format="4">
  <BehaviorTree ID="FireWatch">
    <Fallback>
      <Sequence>
        <IsFire name="is_fire"/>
        <RaiseAlarm name="raise_alarm"/>
      </Sequence>
      <Inspect name="inspect"/>
    </Fallback>
  </BehaviorTree>
</root>
