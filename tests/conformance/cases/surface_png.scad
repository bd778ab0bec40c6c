// surface() of a grey PNG, plain and inverted (OpenSCAD's formula: negative heights).
surface(file = "surface_image.png");
translate([0, 8, 0]) surface(file = "surface_image.png", invert = true, center = true);
