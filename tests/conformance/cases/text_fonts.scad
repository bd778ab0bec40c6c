// Our own case: text() in several fonts (fontconfig patterns), sizes and $fn/$fa/$fs.
linear_extrude(height = 1) text("Hello, World");
translate([0, 15, 0]) linear_extrude(height = 2) text("Wg,qj!", size = 7, font = "Liberation Serif:style=Bold");
translate([0, 30, 0]) linear_extrude(height = 1) text("Mono 0O", size = 6, font = "DejaVu Sans Mono", $fn = 40);
translate([0, 45, 0]) linear_extrude(height = 1) text("fi ffl", size = 3, font = "DejaVu Serif:style=Italic", $fs = 0.1, $fa = 2);
translate([0, 60, 0]) linear_extrude(height = 1) text("No such font", size = 5, font = "Nonexistent Font XYZ");
translate([0, 75, 0]) linear_extrude(height = 1) text("K\u00e9rning AV To", size = 4, font = "Liberation Sans:style=Bold Italic");
