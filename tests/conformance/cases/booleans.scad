// Our own case: nested booleans with rotations and coplanar faces.
difference() {
  union() {
    cube([10, 10, 10], center = true);
    rotate([0, 0, 45]) cube([6, 6, 14], center = true);
  }
  intersection() {
    sphere(r = 6.5, $fn = 24);
    cube([20, 20, 4], center = true);
  }
  for (a = [0, 90]) rotate([a, 0, 0]) cylinder(h = 30, r = 1.5, center = true, $fn = 12);
}
