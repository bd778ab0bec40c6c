// minkowski() of a union of cubes (pieces from the tree) with a cylinder, and a 2D one of a
// concave polygon with a circle, extruded.
minkowski() {
  union() { cube([8, 2, 2]); cube([2, 8, 2]); translate([6, 0, 0]) cube([2, 8, 2]); }
  cylinder(r = 0.5, h = 1, $fn = 8);
}
translate([15, 0, 0]) linear_extrude(2) minkowski() {
  polygon([[0, 0], [6, 0], [6, 6], [4, 6], [4, 2], [0, 2]]);
  circle(0.5, $fn = 8);
}
