// Gmsh's most common size control: a Distance field to curves and points, thresholded.
// A channel [0, 2] x [0, 1] with a cylinder of radius 0.15 at (0.5, 0.5): the size is SizeMin
// within DistMin of the cylinder and of the point (1.6, 0.25), SizeMax beyond DistMax, linear
// in between. docs/sizing.md compares frontmesh's mesh of this file with Gmsh's.
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;

Point(1) = {0, 0, 0};
Point(2) = {2, 0, 0};
Point(3) = {2, 1, 0};
Point(4) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};

Point(5) = {0.5, 0.5, 0};   // centre
Point(6) = {0.65, 0.5, 0};
Point(7) = {0.5, 0.65, 0};
Point(9) = {0.35, 0.5, 0};
Point(10) = {0.5, 0.35, 0};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 9};
Circle(7) = {9, 5, 10};
Circle(8) = {10, 5, 6};

Point(8) = {1.6, 0.25, 0};  // a refinement point, not in the geometry

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

Field[1] = Distance;
Field[1].CurvesList = {5, 6, 7, 8};
Field[1].PointsList = {8};
Field[1].NumPointsPerCurve = 100;  // Gmsh >= 4.9 also reads Sampling

Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.01;
Field[2].SizeMax = 0.08;
Field[2].DistMin = 0.03;
Field[2].DistMax = 0.5;

Background Field = 2;
