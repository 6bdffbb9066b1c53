<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback name="root" memory="false">
      <SubTree ID="WallFollow" name="wall follow" front="{front}"/>
      <RenderTestFollow name="follow line" kp="19" error="{error}"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="WallFollow">
    <Sequence name="avoid" memory="false">
      <RenderTestClose name="obstacle close" distance="{front}" threshold="0.11"/>
      <RenderTestTurn name="turn right" speed="40"/>
    </Sequence>
  </BehaviorTree>
</root>
