// polyhedron() with two faces flipped: OpenSCAD leaves it out of the union (not closed as
// oriented), so only the cubes remain.
pts = [[0,0,0],[2,0,0],[2,2,0],[0,2,0],[0,0,2],[2,0,2],[2,2,2],[0,2,2]];
polyhedron(pts, [[0,1,2,3],[0,1,5,4],[7,6,5,4],[5,6,2,1],[2,3,7,6],[7,4,0,3]]);
translate([1, 1, 1]) cube(2);
translate([5, 0, 0]) cube(1);
