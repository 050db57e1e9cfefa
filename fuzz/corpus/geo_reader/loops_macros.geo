n = 6; r = 1;
For i In {0 : n - 1}
  Point(i + 1) = {r * Cos(2 * Pi * i / n), r * Sin(2 * Pi * i / n), 0, 0.1};
EndFor
For i In {1 : n}
  Line(i) = {i, i % n + 1};
EndFor
Curve Loop(1) = {1 : n};
If (n > 3)
  Plane Surface(1) = {1};
EndIf
pts[] = {1, 2};
Printf("done %g", #pts[]);
