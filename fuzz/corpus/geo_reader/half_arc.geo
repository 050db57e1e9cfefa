Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2}; Point(3) = {2, 0, 0, 0.2};
Circle(1) = {1, 2, 3}; Line(2) = {3, 1};
Curve Loop(1) = {1, 2};
Plane Surface(1) = {1};
