// Our own case: text() in both horizontal and both vertical directions, right-to-left scripts
// shaped by HarfBuzz (Arabic joining forms, Hebrew), and a script and language given.
linear_extrude(height = 1) text("abc", direction = "rtl");
translate([30, 0, 0]) linear_extrude(height = 1) text("Ttb", direction = "ttb", $fn = 40);
translate([50, 0, 0]) linear_extrude(height = 1) text("Btt", size = 6, direction = "btt");
translate([0, 20, 0]) linear_extrude(height = 1) text("\u0645\u0631\u062d\u0628\u0627 \u0628\u0627\u0644\u0639\u0627\u0644\u0645", font = "DejaVu Sans");
translate([0, 40, 0]) linear_extrude(height = 1) text("\u05e9\u05dc\u05d5\u05dd", font = "DejaVu Sans", halign = "center");
translate([0, 60, 0]) linear_extrude(height = 1) text("\u00e9 \u00f1 \u00c5", size = 6, script = "latin", language = "fr");
