<?xml version="1.0" encoding="UTF-8"?>
<!--
  The house-search behavior tree of the seed thesis (sections 4.2 and 5, appendix E), in
  BehaviorTree.CPP v4 XML (opens in Groot2). Leaves are the thesis's Behavior Designer tasks;
  specs/house_search/mission.json binds them to the policy actions move, communicate and search.

  Entry (figure 16): a Fallback whose first child is the whole mission (the "Behavior Tree
  Reference" MoveThroughRooms) and whose last child is the fail-safe ("Scenario aborted -
  returning to starting point"), which runs only when the mission fails. Between them, the
  return home: the mission runs while the battery lasts (a ReactiveSequence re-reads the
  battery on every tick and halts the mission when it is low); then the robot announces its
  return and moves to the starting point, as the policy ReturnWhenLow obliges (it forbids
  search and obliges move below 25 %), instead of failing into the fail-safe.
-->
<root BTCPP_format="4" main_tree_to_execute="HouseSearch">

  <BehaviorTree ID="HouseSearch">
    <Fallback name="Entry">
      <ReactiveSequence name="WhileBatteryLasts">
        <Inverter name="BatteryNotLow">
          <BatteryLow name="BatteryLowDuringMission"/>
        </Inverter>
        <SubTree ID="MoveThroughRooms" name="BehaviorTreeReference"/>
      </ReactiveSequence>
      <SubTree ID="ReturnHome" name="ReturnHomeBehavior"/>
      <Sequence name="FailSafe">
        <HumanInstructions name="AnnounceAbort" message="Scenario aborted - returning to starting point" button="OK"/>
        <MoveTowardsLocation name="MoveTowardsStartingPoint" target="StartPoint"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <!-- The battery is low (under 25 %): tell the operator and drive back to the starting point.
       A mission that failed for another reason finds the battery not low and goes on to the
       fail-safe. -->
  <BehaviorTree ID="ReturnHome">
    <Sequence name="ReturnHome">
      <BatteryLow name="BatteryLow"/>
      <HumanInstructions name="AnnounceReturn" message="Battery low - returning to the starting point" button="OK"/>
      <MoveTowardsLocation name="MoveHome" target="StartPoint"/>
    </Sequence>
  </BehaviorTree>

  <!-- Figure 17 and chapter 3.2: front door, hallway, the stairs check, rooms 1-5 on the
       ground floor, the stairs, rooms 6-11 upstairs; the scenario ends in room 11. -->
  <BehaviorTree ID="MoveThroughRooms">
    <Sequence name="MoveThroughRooms">
      <SubTree ID="FrontDoor" name="FrontDoorBehavior"/>
      <SubTree ID="GoToRoom" name="GoToHallway" room="Hallway"/>
      <SubTree ID="CheckStairs" name="CheckTheStairs"/>
      <SubTree ID="SearchRoom" name="SearchRoom1" room="Room1"/>
      <SubTree ID="SearchRoom" name="SearchRoom2" room="Room2"/>
      <SubTree ID="SearchRoom" name="SearchRoom3" room="Room3"/>
      <SubTree ID="SearchRoom" name="SearchRoom4" room="Room4"/>
      <SubTree ID="SearchRoom" name="SearchRoom5" room="Room5"/>
      <SubTree ID="GoToRoom" name="GoUpstairs" room="Stairs"/>
      <SubTree ID="SearchRoom" name="SearchRoom6" room="Room6"/>
      <SubTree ID="SearchRoom" name="SearchRoom7" room="Room7"/>
      <SubTree ID="SearchRoom" name="SearchRoom8" room="Room8"/>
      <SubTree ID="SearchRoom" name="SearchRoom9" room="Room9"/>
      <SubTree ID="SearchRoom" name="SearchRoom10" room="Room10"/>
      <SubTree ID="SearchRoom" name="SearchRoom11" room="Room11"/>
    </Sequence>
  </BehaviorTree>

  <!-- Figure 18: spot the front door, tell the operator, move to it, report. -->
  <BehaviorTree ID="FrontDoor">
    <Sequence name="FrontDoor">
      <WithinSight name="FrontDoorInSight" targetTag="Door"/>
      <HumanInstructions name="ReportFrontDoor" message="Front door spotted" button="Continue"/>
      <MoveTowardsLocation name="MoveTowardsFrontDoor" target="FrontDoor"/>
      <HumanInstructions name="ReachedFrontDoor" message="Reached the front door. Continue the mission?" button="Continue"/>
    </Sequence>
  </BehaviorTree>

  <!-- Figure 19: move towards a room; a door in the way aborts the movement (the thesis's
       lower-priority abort, here a ReactiveFallback re-checked on every tick): tell the
       operator, open the door, then keep moving. The door branch is a ReactiveSequence so that
       its conditions are re-checked while it runs (a plain Sequence would resume at the running
       HumanInstructions without looking at the door again). -->
  <BehaviorTree ID="GoToRoom">
    <ReactiveFallback name="MoveTowardsRoom">
      <ForceFailure name="ThenKeepMoving">
        <ReactiveSequence name="DoorInTheWay">
          <WithinSight name="DoorInSight" targetTag="Door"/>
          <Inverter name="DoorNotOpened">
            <IsDoorOpen name="DoorOpened"/>
          </Inverter>
          <Sequence name="OpenIt">
            <HumanInstructions name="AnnounceDoor" message="A door is in the way. Opening it." button="Open"/>
            <OpenDoor name="OpenTheDoor"/>
          </Sequence>
        </ReactiveSequence>
      </ForceFailure>
      <MoveTowardsLocation name="MoveTowardsRoom" target="{room}"/>
    </ReactiveFallback>
  </BehaviorTree>

  <!-- Figures 20 and 28: two boobytrap scans, announced before, during and after; each Wait
       runs for 3 s; an Inverter turns "no boobytrap in sight" into SUCCESS. A boobytrap makes
       the sub-tree fail (and the Boobytrap policy fire). -->
  <BehaviorTree ID="CheckStairs">
    <Sequence name="CheckStairs">
      <HumanInstructions name="AnnounceStairsScan" message="Scanning the stairs for boobytraps" button="OK"/>
      <Wait name="ScanStairs" seconds="3"/>
      <Inverter name="NoBoobytrapOnStairs">
        <WithinSight name="BoobytrapOnStairs" targetTag="Boobytrap"/>
      </Inverter>
      <HumanInstructions name="AnnounceRouteScan" message="Scanning the route to the next door" button="OK"/>
      <Wait name="ScanRoute" seconds="3"/>
      <Inverter name="NoBoobytrapOnRoute">
        <WithinSight name="BoobytrapOnRoute" targetTag="Boobytrap"/>
      </Inverter>
      <HumanInstructions name="AnnounceScanDone" message="No boobytraps found. Continuing." button="OK"/>
    </Sequence>
  </BehaviorTree>

  <!-- One room (figure 29): reach it, deal with what is in sight, set the consolidation point
       and the search order with the operator, search. -->
  <BehaviorTree ID="SearchRoom">
    <Sequence name="SearchRoom">
      <SubTree ID="GoToRoom" name="GoToRoom" room="{room}"/>
      <SubTree ID="HandleHazards" name="HandleHazards"/>
      <HumanInstructions name="ConsolidationPoint" message="Consolidation point set. I search the left side, you the right side." button="OK"/>
      <Search name="SearchArea" area="{room}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="HandleHazards">
    <Sequence name="HandleHazards">
      <SubTree ID="BoobytrapBehavior" name="BoobytrapBehavior"/>
      <SubTree ID="FireOrBombBehavior" name="FireOrBombBehavior"/>
      <SubTree ID="DangerousObjectBehavior" name="DangerousObjectBehavior"/>
    </Sequence>
  </BehaviorTree>

  <!-- Figure 30: a boobytrap in sight: report it and wait until it is cleared. The Boobytrap
       policy forbids moving and searching meanwhile; a boobytrap that stays makes it fail. -->
  <BehaviorTree ID="BoobytrapBehavior">
    <Fallback name="Boobytrap">
      <Inverter name="NoBoobytrap">
        <WithinSight name="BoobytrapInSight" targetTag="Boobytrap"/>
      </Inverter>
      <Sequence name="HandleBoobytrap">
        <HumanInstructions name="ReportBoobytrap" message="Possible boobytrap spotted. Waiting for instructions." button="OK"/>
        <Wait name="WaitForClearance" seconds="3"/>
        <Inverter name="BoobytrapCleared">
          <WithinSight name="BoobytrapStillInSight" targetTag="Boobytrap"/>
        </Inverter>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <!-- Figure 32: a large fire or a bomb about to explode: examine it, warn the operator, leave
       the building, ask whether to proceed. -->
  <BehaviorTree ID="FireOrBombBehavior">
    <Fallback name="FireOrBomb">
      <Inverter name="NoFireOrBomb">
        <Fallback name="FireOrBombInSight">
          <WithinSight name="LargeFireInSight" targetTag="LargeFire"/>
          <WithinSight name="BombAboutToExplodeInSight" targetTag="Bomb.aboutToExplode"/>
        </Fallback>
      </Inverter>
      <Sequence name="EscapeHazard">
        <MoveTowardsObject name="ExamineHazard" target="Hazard"/>
        <HumanInstructions name="WarnOperator" message="Danger: moving outside. Please do the same." button="OK"/>
        <MoveTowardsLocation name="LeaveBuilding" target="StartPoint"/>
        <HumanInstructions name="AskToProceed" message="Outside. Proceed with the mission?" button="Proceed"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <!-- Figure 31: a dangerous object (a weapon) in sight: move to it, report it, pick it up on
       the operator's order. -->
  <BehaviorTree ID="DangerousObjectBehavior">
    <Fallback name="DangerousObject">
      <Inverter name="NoWeapon">
        <WithinSight name="WeaponInSight" targetTag="Weapon"/>
      </Inverter>
      <Sequence name="HandleWeapon">
        <MoveTowardsObject name="MoveTowardsWeapon" target="Weapon"/>
        <HumanInstructions name="ReportWeapon" message="Weapon found. Shall I pick it up?" button="Pick up"/>
        <PickUp name="PickUpWeapon" target="Weapon"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <TreeNodesModel>
    <Action ID="MoveTowardsLocation">
      <input_port name="target" type="std::string">Waypoint tag to move to (StartPoint, FrontDoor, Hallway, Room1..Room11, Stairs)</input_port>
    </Action>
    <Action ID="MoveTowardsObject">
      <input_port name="target" type="std::string">Tag of the object in sight to approach</input_port>
    </Action>
    <Action ID="HumanInstructions">
      <input_port name="message" type="std::string">Text shown to the operator</input_port>
      <input_port name="button" type="std::string">Text on the button that continues</input_port>
    </Action>
    <Condition ID="WithinSight">
      <input_port name="targetTag" type="std::string">Ontology class that must be in sight</input_port>
    </Condition>
    <Condition ID="IsDoorOpen"/>
    <Condition ID="BatteryLow"/>
    <Action ID="OpenDoor"/>
    <Action ID="PickUp">
      <input_port name="target" type="std::string">Tag of the object to pick up</input_port>
    </Action>
    <Action ID="Search">
      <input_port name="area" type="std::string">The room to scan</input_port>
    </Action>
    <Action ID="Wait">
      <input_port name="seconds" type="double" default="3">How long to wait</input_port>
    </Action>
    <SubTree ID="GoToRoom">
      <input_port name="room"/>
    </SubTree>
    <SubTree ID="SearchRoom">
      <input_port name="room"/>
    </SubTree>
  </TreeNodesModel>
</root>
