// Three surfaces sharing curves: a plate of two materials (left, right) with a circular
// inclusion in the left one. Used by the thread tests (surfaces are meshed in parallel) and as
// an example of conforming multi-material meshes.
lc = 0.04;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(3) = {2, 0, 0, lc};
Point(4) = {2, 1, 0, lc};
Point(5) = {1, 1, 0, lc};
Point(6) = {0, 1, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Line(7) = {2, 5};
// the inclusion: centre (0.5, 0.5), radius 0.25, four quarter arcs
Point(7) = {0.5, 0.5, 0, lc};
Point(8) = {0.75, 0.5, 0, lc};
Point(9) = {0.5, 0.75, 0, lc};
Point(10) = {0.25, 0.5, 0, lc};
Point(11) = {0.5, 0.25, 0, lc};
Circle(8) = {8, 7, 9};
Circle(9) = {9, 7, 10};
Circle(10) = {10, 7, 11};
Circle(11) = {11, 7, 8};
Curve Loop(1) = {1, 7, 5, 6};
Curve Loop(2) = {8, 9, 10, 11};
Curve Loop(3) = {2, 3, 4, -7};
Plane Surface(1) = {1, 2};
Plane Surface(2) = {2};
Plane Surface(3) = {3};
Field[1] = MathEval;
Field[1].F = "0.01 + 0.05 * sqrt((x - 0.5)^2 + (y - 0.5)^2)";
Background Field = 1;
Physical Surface("matrix", 1) = {1};
Physical Surface("inclusion", 2) = {2};
Physical Surface("right", 3) = {3};
Physical Curve("outer", 10) = {1, 2, 3, 4, 5, 6};
Physical Curve("interface", 11) = {7};
Physical Curve("inclusion boundary", 12) = {8, 9, 10, 11};
