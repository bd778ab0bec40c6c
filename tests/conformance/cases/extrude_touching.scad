// Our own case: extrusions whose top, scaled to a segment or a point, is reached by walls of
// two parts (they touch along it): OpenSCAD 2021.01 cannot convert them ("The given mesh is not
// closed!") and leaves them out of the union; gestalt does the same, with a warning.
cube(2);
translate([4, 0, 0]) linear_extrude(height = 3, slices = 20, scale = [0, 1]) { translate([1, 0]) square(1, true); translate([-1, 0]) square(1, true); }
translate([8, 0, 0]) linear_extrude(height = 3, scale = 0) { translate([1, 0]) square(1, true); translate([-1, 0]) square(1, true); }
translate([12, 0, 0]) linear_extrude(height = 3, twist = 180, scale = [0, 1]) difference() { square(2, true); translate([-0.5, 0]) square(1, true); }
translate([16, 0, 0]) linear_extrude(height = 3, scale = [1, 0]) { translate([.5, 0]) square(); translate([-.5, 0]) square(); }
