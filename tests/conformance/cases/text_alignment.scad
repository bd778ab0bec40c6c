// Our own case: text() alignment (halign, valign), spacing, a negative size (turned half
// a turn), and text cut into and revolved from other shapes.
for (h = [0 : 2], v = [0 : 3])
  translate([h * 60, v * 20, 0]) linear_extrude(height = 1)
    text("Align", size = 6, halign = ["left", "center", "right"][h], valign = ["baseline", "top", "center", "bottom"][v]);
translate([0, 90, 0]) linear_extrude(height = 1) text("wide", spacing = 1.6);
translate([0, 110, 0]) linear_extrude(height = 1) text("tight", spacing = 0.7);
translate([60, 110, 0]) linear_extrude(height = 1) text("Neg", size = -5);
translate([0, 130, 0]) difference() { cube([40, 12, 4]); translate([2, 2, 2]) linear_extrude(height = 3) text("CUT", size = 8); }
translate([80, 130, 0]) rotate_extrude($fn = 24) translate([5, 0]) text("r", size = 6);
