// projection(cut = true) where faces lie in z = 0: a cube standing on it and one hanging under it.
linear_extrude(1) projection(cut = true) cube([3, 2, 1]);
translate([5, 0, 0]) linear_extrude(1) projection(cut = true) translate([0, 0, -1]) cube([2, 2, 1]);
