# A tour of braidlang.  Run it with:  braidlang examples/tour.brd
#
# Robots move without collisions along the tracks of a graph G.  Their
# configurations form a space; its fundamental group is the graph braid group
# B_n(G): every loop of the robots, up to deformation, is an element of it.
#
# This transcript runs the statements of examples/tour.brd as the REPL shows them.
# Check it with:  braidlang --test examples/tour.tst

brd> Print("1. The triod: three edges at one vertex v.\n");
1. The triod: three edges at one vertex v.

# A graph is built by the paper's steps: a segment, then a hanging edge at v.
brd> T := graph
>   segment a - v - b;
>   add hanging edge v - c;
> end;
<graph with 4 vertices and 3 edges>
brd> Print(T, "\n");
<graph with 4 vertices and 3 edges>

# The discrete space UD(T, 2) of exactly this graph is a circle, so B_2(T) = Z.
brd> B := DiscreteBraidGroup(T, 2);
<fp group with 1 generator and 0 relators>
brd> Print("B_2(T) = ", B, ", abelian invariants ", AbelianInvariants(B), "\n");
B_2(T) = <fp group with 1 generator and 0 relators>, abelian invariants [ 0 ]

# Its one generator is a motion: the two robots swap places using the third edge.
brd> Print("Its generator, as a motion of two robots:\n");
Its generator, as a motion of two robots:
brd> g := GeneratorsOfGroup(B)[1];
g1
brd> Print(g, ": ", Description(g), "\n");
g1: the robots at a and v exchange places, passing at v [made as: two robots swap at v using edges 3, 2, 1]
brd> Print(DescribeMotion(Motion(g)), "\n");
robot at v moves along edge 3 to c
robot at a moves along edge 1 to v
robot at v moves along edge 2 to b
robot at c moves along edge 3 to v
robot at v moves along edge 1 to a
robot at b moves along edge 2 to v

# Three robots need a subdivided triod (MATH.md 2): UD(T, 3) itself is a tree.
brd> Print("3 robots, exactly on T: ", DiscreteBraidGroup(T, 3), "\n");
3 robots, exactly on T: <fp group with 0 generators and 0 relators>
brd> Print("3 robots, topologically: ", BraidGroup(T, 3), " on ",
>       GraphOfMotion(BraidGroup(T, 3)), "\n");
3 robots, topologically: <fp group with 3 generators and 0 relators> on <graph with 7 vertices and 6 edges>
brd> Print("\n2. A tree and the rank formula of lem:2pointTreeGroupsUnordered.\n");

2. A tree and the rank formula of lem:2pointTreeGroupsUnordered.

# For a tree, B_2 is free of rank sum (deg v - 1)(deg v - 2)/2.
brd> H := graph
>   segment a - u - v - b;
>   add hanging edge u - c;
>   add hanging edge v - d;
>   add hanging edge v - e;
> end;
<graph with 7 vertices and 6 edges>
brd> rank := Sum(Vertices(H), v -> (Degree(H, v) - 1) * (Degree(H, v) - 2) / 2);
4
brd> BH := SimplifiedFpGroup(BraidGroup(H, 2));
<fp group with 4 generators and 0 relators>
brd> Print("predicted rank ", rank, "; computed ", BH, "\n");
predicted rank 4; computed <fp group with 4 generators and 0 relators>
brd> Assert(Length(GeneratorsOfGroup(BH)) = rank and Length(RelatorsOfFpGroup(BH)) = 0);
brd> Print("\n3. The Kuratowski graphs: UD(G, 2) is a closed surface.\n");

3. The Kuratowski graphs: UD(G, 2) is a closed surface.

# The Z/2 in H_1 is the mark of non-planarity (Ko-Park); the Euler
# characteristic is that of a non-orientable surface.
brd> for G in [CompleteGraph(5), CompleteBipartiteGraph(3, 3)] do
>   S := SimplifiedFpGroup(BraidGroup(G, 2));
>   Print(S, " with abelian invariants ", AbelianInvariants(S),
>         ", Euler characteristic ", EulerCharacteristic(G, 2), "\n");
> od;
<fp group with 7 generators and 1 relator> with abelian invariants [ 0, 0, 0, 0, 0, 0, 2 ], Euler characteristic -5
<fp group with 5 generators and 1 relator> with abelian invariants [ 0, 0, 0, 0, 2 ], Euler characteristic -3
brd> Print("\n4. A light planar graph: every relator is a commutator.\n");

4. A light planar graph: every relator is a commutator.

# Two triangles joined by a corridor: a robot can circle one triangle while
# the other circles the other, and these two motions commute.
brd> L := graph
>   segment a - b - c - d - e - f;
>   close cycle a - c;
>   close cycle d - f;
> end;
<graph with 6 vertices and 7 edges>
brd> Print("light planar: ", IsLightPlanar(L), "\n");
light planar: true
brd> BL := SimplifiedFpGroup(BraidGroup(L, 2));
<fp group with 4 generators and 1 relator>
brd> Print(BL, ": ", LatexString(BL), "\n");
<fp group with 4 generators and 1 relator>: \langle g_1, g_2, g_3, g_4 \mid [g_1, g_4] \rangle
brd> for r in RelatorsOfFpGroup(BL) do Print("  relator ", r, "\n"); od;
  relator g1^-1*g4*g1*g4^-1
brd> for x in GeneratorsOfGroup(BL) do Print("  ", x, ": ", Description(x), "\n"); od;
  g1: the robot at a runs once around the cycle a - c - b - a (edges 6, 2, 1); the robot at b steps aside and returns [made as: one robot runs around the cycle closed by edge 6]
  g2: the robots at a and b exchange places, together going once around the cycle a - c - b - a (edges 6, 2, 1) [made as: stable letter of the cycle closed by edge 6 (a - c): one robot crosses it]
  g3: the robots at a and b exchange places, together going once around the cycle d - f - e - d (edges 7, 5, 4) [made as: stable letter of the cycle closed by edge 7 (d - f): one robot crosses it]
  g4: the robot at b goes to d, runs once around the cycle d - f - e - d (edges 7, 5, 4) and comes back; the other robot stays at a [made as: one robot runs around the cycle closed by edge 7]
brd> Print("\n5. Planning a motion and checking homotopy.\n");

5. Planning a motion and checking homotopy.

# PlanMotion makes the fewest moves; the paper's planner is method "kurlin".
brd> m := PlanMotion(T, ["a", "b"], ["b", "c"]);
<motion of 2 robots in 2 steps from [a, b] to [b, c]>
brd> Print(m, "\n");
<motion of 2 robots in 2 steps from [a, b] to [b, c]>
brd> Print(DescribeMotion(m), "\n");
robot at a moves along edge 1 to v
robot at v moves along edge 3 to c

# Homotopy is decided exactly (MATH.md 6): going there and back is trivial,
# the swap of the triod is not.
brd> Print("m * m^-1 is null-homotopic: ", IsNullHomotopic(m * m^-1), "\n");
m * m^-1 is null-homotopic: true
brd> Print("the swap is null-homotopic: ", IsNullHomotopic(Motion(g)), "\n");
the swap is null-homotopic: false
brd> Print("the swap, twice, as a word: ", Word(B, Motion(g)^2), "\n");
the swap, twice, as a word: g1^2

# Graph braid groups are torsion-free, so every element but the identity has
# infinite order; words are compared through their motions.
brd> Print("Order(g) = ", Order(g), ", Size(B) = ", Size(B), ", g^2 = g*g: ", g^2 = g*g, "\n");
Order(g) = infinity, Size(B) = infinity, g^2 = g*g: true
brd> K4 := BraidGroup(CompleteGraph(4), 2);;
brd> Print("B_2(K_4) is abelian: ", IsAbelian(K4), "\n");
B_2(K_4) is abelian: false
brd> Print("Verify(B): ", Verify(B).text, "\n");
Verify(B): verification passed
  [ok  ] generators are loops at the base: the generator motion is a valid loop at [a, v]
  [ok  ] relators are null-homotopic: there are no relators
  [ok  ] abelianization is H_1: H_1 = Z from the Morse complex (1 critical configuration, 1 critical 1-cell, 0 critical squares); the abelianization is Z; the generators' classes generate H_1
