# A CI script: known facts about graph braid groups, checked with Assert.
# Run it with:  braidlang examples/ci_checks.brd   (exit status 1 if one fails)
#
# Each check is a theorem (MATH.md section 7) compared with what the engine
# computes; a failed Assert stops the script with its position.
#
# This transcript runs the statements of examples/ci_checks.brd as the REPL shows them.
# Check it with:  braidlang --test examples/ci_checks.tst

brd> Check := function(name, ok)
>   Assert(ok, Concatenation("failed: ", name));
>   Print("ok  ", name, "\n");
> end;
function( name, ok ) ... end
brd> IsFree := B -> Length(RelatorsOfFpGroup(SimplifiedFpGroup(B))) = 0;
function( B ) ... end
brd> Zeros := k -> ListWithIdenticalEntries(k, 0);
function( k ) ... end

# UD(T, 2) of the triod is a circle.
brd> Check("B_2(triod) = Z", AbelianInvariants(BraidGroup(Triod(), 2)) = [0]
>       and IsFree(BraidGroup(Triod(), 2)));
ok  B_2(triod) = Z

# lem:2pointTreeGroupsUnordered: B_2(tree) is free of rank
# sum (deg v - 1)(deg v - 2)/2.
brd> for seed in [1..6] do
>   T := RandomTree(9, seed);
>   B := SimplifiedFpGroup(BraidGroup(T, 2));
>   Check(Concatenation("tree rank formula, random tree ", String(seed)),
>         IsFree(B) and Length(GeneratorsOfGroup(B)) = TreeBraidRank(T));
> od;
ok  tree rank formula, random tree 1
ok  tree rank formula, random tree 2
ok  tree rank formula, random tree 3
ok  tree rank formula, random tree 4
ok  tree rank formula, random tree 5
ok  tree rank formula, random tree 6

# Stars: rank H_1(B_n(K_{1,k})) = (k-2) C(n+k-2, n-1) - C(n+k-2, n) + 1.
brd> for k in [3..5] do
>   for n in [2, 3] do
>     Check(Concatenation("star formula, k = ", String(k), ", n = ", String(n)),
>           AbelianInvariants(BraidGroup(Star(k), n)) = Zeros(StarBraidRank(n, k)));
>   od;
> od;
ok  star formula, k = 3, n = 2
ok  star formula, k = 3, n = 3
ok  star formula, k = 4, n = 2
ok  star formula, k = 4, n = 3
ok  star formula, k = 5, n = 2
ok  star formula, k = 5, n = 3

# Cycles: B_n(C_m) = Z (the robots can only rotate together).
brd> for n in [2, 3] do
>   Check(Concatenation("B_", String(n), "(cycle) = Z"),
>         AbelianInvariants(BraidGroup(Cycle(n + 2), n)) = [0]);
> od;
ok  B_2(cycle) = Z
ok  B_3(cycle) = Z

# The Kuratowski graphs: OD(G, 2) is an orientable surface of genus 6 (K_5)
# and 4 (K_{3,3}); UD(G, 2) has half its Euler characteristic.
brd> K5 := CompleteGraph(5);
<graph with 5 vertices and 10 edges>
brd> K33 := CompleteBipartiteGraph(3, 3);
<graph with 6 vertices and 9 edges>
brd> Check("chi OD(K_5, 2) = -10", EulerCharacteristic(K5, 2, true) = -10);
ok  chi OD(K_5, 2) = -10
brd> Check("chi UD(K_5, 2) = -5", EulerCharacteristic(K5, 2) = -5);
ok  chi UD(K_5, 2) = -5
brd> Check("chi OD(K_33, 2) = -6", EulerCharacteristic(K33, 2, true) = -6);
ok  chi OD(K_33, 2) = -6
brd> Check("chi UD(K_33, 2) = -3", EulerCharacteristic(K33, 2) = -3);
ok  chi UD(K_33, 2) = -3

# Ko-Park: for 3-connected G, H_1(B_2 G) = Z^b1 + Z/2 if G is non-planar,
# Z^(b1 + 1) if planar.
brd> named := [ ["K_5", K5, [0, 0, 0, 0, 0, 0, 2]],
>            ["K_33", K33, [0, 0, 0, 0, 2]],
>            ["wheel W_4", Wheel(4), [0, 0, 0, 0, 0]],
>            ["wheel W_5", Wheel(5), [0, 0, 0, 0, 0, 0]],
>            ["Petersen", Petersen(), [0, 0, 0, 0, 0, 0, 2]] ];
[ [ "K_5", <graph with 5 vertices and 10 edges>, [ 0, 0, 0, 0, 0, 0, 2 ] ], [ "K_33", <graph with 6 vertices and 9 edges>, [ 0, 0, 0, 0, 2 ] ], [ "wheel W_4", <graph with 5 vertices and 8 edges>, [ 0, 0, 0, 0, 0 ] ], [ "wheel W_5", <graph with 6 vertices and 10 edges>, [ 0, 0, 0, 0, 0, 0 ] ], [ "Petersen", <graph with 10 vertices and 15 edges>, [ 0, 0, 0, 0, 0, 0, 2 ] ] ]
brd> for x in named do
>   Check(Concatenation("H_1(B_2(", x[1], "))"),
>         AbelianInvariants(BraidGroup(x[2], 2)) = x[3]
>         and ThreeConnectedInvariants(x[2]) = x[3]);
> od;
ok  H_1(B_2(K_5))
ok  H_1(B_2(K_33))
ok  H_1(B_2(wheel W_4))
ok  H_1(B_2(wheel W_5))
ok  H_1(B_2(Petersen))

# Gal's formula gives the Euler characteristic of the topological space.
brd> for x in [["star K_14", Star(4)], ["theta", Theta(3)], ["K_33", K33]] do
>   Check(Concatenation("Gal's formula, 3 robots on ", x[1]),
>         EulerCharacteristic(SmallestSubdivision(x[2], 3), 3) = GalEulerCharacteristic(x[2], 3));
> od;
ok  Gal's formula, 3 robots on star K_14
ok  Gal's formula, 3 robots on theta
ok  Gal's formula, 3 robots on K_33

# Planning: the default planner makes the fewest moves, the paper's is valid.
brd> F := Grid(3, 3);
<graph with 9 vertices and 12 edges>
brd> start := ["1,1", "1,2", "1,3"];
[ "1,1", "1,2", "1,3" ]
brd> goal := ["3,1", "3,2", "3,3"];
[ "3,1", "3,2", "3,3" ]
brd> best := PlanMotion(F, start, goal);
<motion of 3 robots in 6 steps from ["1,1", "1,2", "1,3"] to ["3,1", "3,2", "3,3"]>
brd> Check("optimal plan is optimal", Length(best) = MinimalNumberOfMoves(F, start, goal));
ok  optimal plan is optimal
brd> Check("paper's plan ends at the goal",
>       Set(EndConfiguration(PlanMotion(F, start, goal, "kurlin"))) = Set(goal));
ok  paper's plan ends at the goal

# Every presentation passes its own verification.
brd> Check("Verify(B_2(K_5))", IsVerified(BraidGroup(K5, 2)));
ok  Verify(B_2(K_5))
brd> Print("all checks passed\n");
all checks passed
