Point(1) = {1, 0, 0, 0.1}; Point(2) = {0, 1, 0, 0.1}; Point(3) = {-1, 0, 0, 0.1}; Point(4) = {0, -1, 0, 0.1};
BSpline(1) = {1, 2, 3, 4, 1};
Curve Loop(1) = {1};
Plane Surface(1) = {1};
Mesh.MeshSizeFactor = 0.5; Mesh.Smoothing = 3;
