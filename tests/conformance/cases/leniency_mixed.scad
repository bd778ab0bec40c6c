// 2D objects among 3D ones: ignored at the top level, in union() and in difference().
cube(2);
square(5);
translate([0, 4, 0]) union() { cube(2); translate([3, 0]) square(2); }
translate([0, 8, 0]) difference() { cube(2); circle(1); }
