# A factory floor: automated carts run on tracks between named stations.
# Run it with:  braidlang examples/factory.brd
#
# The track layout is a graph; carts are robots that may never share a
# station or a track segment at the same time.  We plan a shift change for
# three carts, compare the optimal plan with the paper's planner
# (alg:MotionPlanningUnordered), and look at what the braid group says.
#
# This transcript runs the statements of examples/factory.brd as the REPL shows them.
# Check it with:  braidlang --test examples/factory.tst


# The main corridor runs from dock1 to dock2 past three junctions; the press,
# the paint shop and the packing line (with its store behind it) are spurs;
# a bypass track lets carts overtake between j1 and j3.
brd> Floor := graph
>   segment dock1 - j1 - j2 - j3 - dock2;
>   add hanging edge j1 - press;
>   add hanging edge j2 - paint;
>   add hanging edge j3 - pack;
>   stretch hanging edge pack - store;
>   add hanging edge j1 - bypass;
>   close cycle bypass - j3;
> end;
<graph with 10 vertices and 10 edges>
brd> Display(Floor);
<graph with 10 vertices and 10 edges>
vertices: dock1, j1, j2, j3, dock2, press, paint, pack, store, bypass
edge 1: dock1 - j1
edge 2: j1 - j2
edge 3: j2 - j3
edge 4: j3 - dock2
edge 5: j1 - press
edge 6: j2 - paint
edge 7: j3 - pack
edge 8: pack - store
edge 9: j1 - bypass
edge 10: bypass - j3

# Any cart may take any job (unordered robots): the carts at dock1, dock2 and
# the press must end up serving the paint shop, the store and dock1.
brd> start := ["dock1", "dock2", "press"];
[ "dock1", "dock2", "press" ]
brd> goal := ["paint", "store", "dock1"];
[ "paint", "store", "dock1" ]
brd> Print("\nfewest possible moves: ", MinimalNumberOfMoves(Floor, start, goal), "\n");

fewest possible moves: 6
brd> fast := PlanMotion(Floor, start, goal);
<motion of 3 robots in 6 steps from [dock1, dock2, press] to [dock1, paint, store]>
brd> Print("\noptimal plan: ", fast, "\n");

optimal plan: <motion of 3 robots in 6 steps from [dock1, dock2, press] to [dock1, paint, store]>
brd> Print(DescribeMotion(fast), "\n");
robot at dock2 moves along edge 4 to j3
robot at j3 moves along edge 7 to pack
robot at pack moves along edge 8 to store
robot at press moves along edge 5 to j1
robot at j1 moves along edge 2 to j2
robot at j2 moves along edge 6 to paint
brd> paper := PlanMotion(Floor, start, goal, "kurlin");
<motion of 3 robots in 8 steps from [dock1, dock2, press] to [dock1, paint, store]>
brd> Print("\nthe paper's planner: ", paper, "\n");

the paper's planner: <motion of 3 robots in 8 steps from [dock1, dock2, press] to [dock1, paint, store]>
brd> Print(DescribeMotion(paper), "\n");
robot at press moves along edge 5 to j1
robot at j1 moves along edge 2 to j2
robot at j2 moves along edge 3 to j3
robot at j3 moves along edge 7 to pack
robot at pack moves along edge 8 to store
robot at dock2 moves along edge 4 to j3
robot at j3 moves along edge 3 to j2
robot at j2 moves along edge 6 to paint
brd> Assert(Length(fast) <= Length(paper));

# Both plans join the same configurations, but they deliver different carts to
# the paint shop, so no deformation turns one into the other.
brd> Print("\nthe two plans are homotopic: ", AreHomotopic(fast, paper), "\n");

the two plans are homotopic: false

# With numbered carts (ordered robots) cart i must end at goal[i].
brd> job := PlanMotion(Floor, start, goal, rec(ordered := true));
<ordered motion of 3 robots in 8 steps from [dock1, dock2, press] to [paint, store, dock1]>
brd> Print("\nnumbered carts: ", job, "\n");

numbered carts: <ordered motion of 3 robots in 8 steps from [dock1, dock2, press] to [paint, store, dock1]>
brd> Print(DescribeMotion(job), "\n");
robot 1 at dock1 moves along edge 1 to j1
robot 1 at j1 moves along edge 2 to j2
robot 1 at j2 moves along edge 6 to paint
robot 2 at dock2 moves along edge 4 to j3
robot 3 at press moves along edge 5 to j1
robot 3 at j1 moves along edge 1 to dock1
robot 2 at j3 moves along edge 7 to pack
robot 2 at pack moves along edge 8 to store

# On the floor the carts run at the same time.  Schedule packs the plan's
# moves into rounds: in a round, carts move along tracks that share no
# station, so none waits for another without need.
brd> shift := Schedule(job);
<schedule of 3 robots in 4 rounds (8 moves)>
brd> Display(shift);
<schedule of 3 robots in 4 rounds (8 moves)>
round 1: robot 1 at dock1 moves along edge 1 to j1; robot 2 at dock2 moves along edge 4 to j3
round 2: robot 1 at j1 moves along edge 2 to j2; robot 2 at j3 moves along edge 7 to pack
round 3: robot 1 at j2 moves along edge 6 to paint; robot 3 at press moves along edge 5 to j1; robot 2 at pack moves along edge 8 to store
round 4: robot 3 at j1 moves along edge 1 to dock1
brd> Print("rounds: ", Makespan(shift), "; no plan takes fewer than ",
>       MakespanLowerBound(Floor, start, goal, true), "\n");
rounds: 4; no plan takes fewer than 3

# Two carts can swap places at a junction with three free tracks: such swaps,
# and a cart running round the bypass loop, generate the braid group.
brd> B := SimplifiedFpGroup(BraidGroup(Floor, 2));
<fp group with 8 generators and 0 relators>
brd> Print("\nB_2(Floor) = ", B, ", abelian invariants ", AbelianInvariants(B), "\n");

B_2(Floor) = <fp group with 8 generators and 0 relators>, abelian invariants [ 0, 0, 0, 0, 0, 0, 0, 0 ]
brd> Print("junctions where two carts can swap: ", EssentialVertices(Floor), "\n");
junctions where two carts can swap: [ "j1", "j2", "j3" ]
