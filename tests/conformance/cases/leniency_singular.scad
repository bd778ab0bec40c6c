// A zero scale of a boolean's result (a Nef polyhedron in OpenSCAD) and of a 2D object
// removes it, with OpenSCAD's warning. (A zero scale of a primitive leaves OpenSCAD a flat
// sheet without volume that is no solid: gestalt removes it too.)
cube(2);
translate([3, 0, 0]) scale([1, 0, 1]) difference() { cube(2); cube(1); }
translate([0, 3, 0]) linear_extrude(1) { square(1); scale([0, 1]) square(2); }
