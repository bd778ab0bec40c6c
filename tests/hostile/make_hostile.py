#!/usr/bin/env python3
"""Writes the hostile inputs of issue 16 into a folder: each file is small and asks for a
stack overflow, quadratic work, a huge allocation, a path outside its folder or wrong geometry.
tests/hostile/run_hostile.sh runs the `gestalt` command on each and checks it is refused (or
read correctly) within a time and memory budget.

usage: make_hostile.py OUT_DIR [--big]   (--big also writes the 2 MB -> 2 GiB 3MF)
"""
import json
import os
import struct
import sys
import zipfile
import zlib

CONTENT_TYPES = ('<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
                 '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
                 '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>')
RELS = ('<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
        '<Relationship Target="/3D/3dmodel.model" Id="rel0" '
        'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>')
MODEL_HEAD = '<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">'
TETRA = ('<mesh><vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/><vertex x="0" y="1" z="0"/>'
         '<vertex x="0" y="0" z="1"/></vertices><triangles><triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/>'
         '<triangle v1="0" v2="3" v3="2"/><triangle v1="1" v2="2" v3="3"/></triangles></mesh>')


def write_3mf(path, model):
    with zipfile.ZipFile(path, 'w', zipfile.ZIP_DEFLATED) as z:
        z.writestr('[Content_Types].xml', CONTENT_TYPES)
        z.writestr('_rels/.rels', RELS)
        z.writestr('3D/3dmodel.model', model)


def threemf_chain(n):
    """n objects, each the only component of the next: the component walk goes n deep."""
    parts = [MODEL_HEAD, '<resources>', f'<object id="1" type="model">{TETRA}</object>']
    for i in range(2, n + 1):
        parts.append(f'<object id="{i}"><components><component objectid="{i - 1}"/></components></object>')
    parts.append(f'</resources><build><item objectid="{n}"/></build></model>')
    return ''.join(parts)


def threemf_doubling(levels, fanout=2):
    """Each level places the previous `fanout` times: fanout^levels placements of one tetrahedron."""
    parts = [MODEL_HEAD, '<resources>', f'<object id="1" type="model">{TETRA}</object>']
    for i in range(2, levels + 2):
        comps = ''.join(f'<component objectid="{i - 1}" transform="1 0 0 0 1 0 0 0 1 {k} 0 0"/>' for k in range(fanout))
        parts.append(f'<object id="{i}"><components>{comps}</components></object>')
    parts.append(f'</resources><build><item objectid="{levels + 1}"/></build></model>')
    return ''.join(parts)


def threemf_inflating(path, inflated_bytes):
    """A model part padded with a comment that deflates ~1000:1."""
    head = (MODEL_HEAD + f'<resources><object id="1" type="model">{TETRA}</object></resources>'
            '<build><item objectid="1"/></build><!--').encode()
    tail = b'--></model>'
    with zipfile.ZipFile(path, 'w', zipfile.ZIP_DEFLATED) as z:
        z.writestr('[Content_Types].xml', CONTENT_TYPES)
        z.writestr('_rels/.rels', RELS)
        with z.open('3D/3dmodel.model', 'w', force_zip64=True) as f:
            f.write(head)
            chunk = b' ' * (1 << 20)
            left = inflated_bytes
            while left > 0:
                f.write(chunk[:min(left, len(chunk))])
                left -= len(chunk)
            f.write(tail)


def gltf(doc, buffers=None):
    doc.setdefault('asset', {'version': '2.0'})
    return json.dumps(doc)


def gltf_nodes(n_nodes, tris):
    """n_nodes nodes all instancing one mesh of `tris` triangles (a fan)."""
    verts = tris + 2
    pos = b''.join(struct.pack('<3f', float(k), float(k * k % 7), 0.0) for k in range(verts))
    idx = b''.join(struct.pack('<3I', 0, k + 1, k + 2) for k in range(tris))
    import base64
    data = pos + idx
    uri = 'data:application/octet-stream;base64,' + base64.b64encode(data).decode()
    doc = {
        'buffers': [{'byteLength': len(data), 'uri': uri}],
        'bufferViews': [{'buffer': 0, 'byteLength': len(pos)}, {'buffer': 0, 'byteOffset': len(pos), 'byteLength': len(idx)}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': verts, 'type': 'VEC3'},
                      {'bufferView': 1, 'componentType': 5125, 'count': 3 * tris, 'type': 'SCALAR'}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0}, 'indices': 1}]}],
        'nodes': [{'mesh': 0, 'translation': [k * 0.5, 0, 0]} for k in range(n_nodes)],
        'scenes': [{'nodes': list(range(n_nodes))}],
    }
    return gltf(doc)


def gltf_no_view(count, as_indices):
    doc = {'accessors': [{'componentType': 5126, 'count': 3, 'type': 'VEC3'}], 'meshes': [{'primitives': [{'attributes': {'POSITION': 0}}]}]}
    if as_indices:
        doc['accessors'].append({'componentType': 5125, 'count': count, 'type': 'SCALAR'})
        doc['meshes'][0]['primitives'][0]['indices'] = 1
    else:
        doc['accessors'][0]['count'] = count
    return gltf(doc)


def gltf_external(uri, length):
    doc = {'buffers': [{'byteLength': length, 'uri': uri}],
           'bufferViews': [{'buffer': 0, 'byteLength': 36}],
           'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 3, 'type': 'VEC3'}],
           'meshes': [{'primitives': [{'attributes': {'POSITION': 0}}]}]}
    return gltf(doc)


def bpt_patch(degree):
    lines = ['1', f'{degree} {degree}']
    for i in range(degree + 1):
        for j in range(degree + 1):
            lines.append(f'{i / degree:.6f} {j / degree:.6f} {((i * 7 + j * 3) % 5) / 5:.6f}')
    return '\n'.join(lines) + '\n'


def obj_l_prism():
    # The L (area 3 per unit thickness... here 2x2 square minus a 1x1 corner): base polygon
    # (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), extruded to z = 2: volume 6, area 2*3 + 8*2... see test.
    base = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    # Start the fan at a reflex-adjacent corner so a fan crosses outside: corner (1,1) first.
    order = [3, 4, 5, 0, 1, 2]
    lines = [f'v {x} {y} 0' for x, y in base] + [f'v {x} {y} 2' for x, y in base]
    bottom = [order[k] + 1 for k in range(6)][::-1]
    top = [order[k] + 7 for k in range(6)]
    lines.append('f ' + ' '.join(map(str, bottom)))
    lines.append('f ' + ' '.join(map(str, top)))
    for k in range(6):
        a, b = k + 1, (k + 1) % 6 + 1
        lines.append(f'f {a} {b} {b + 6} {a + 6}')
    return '\n'.join(lines) + '\n'


def cube_obj(side):
    v = [(x, y, z) for x in (0, side) for y in (0, side) for z in (0, side)]
    faces = [(1, 2, 4, 3), (5, 7, 8, 6), (1, 5, 6, 2), (3, 4, 8, 7), (1, 3, 7, 5), (2, 6, 8, 4)]
    return ''.join(f'v {x!r} {y!r} {z!r}\n' for x, y, z in v) + ''.join('f ' + ' '.join(map(str, f)) + '\n' for f in faces)


def main():
    out = sys.argv[1]
    big = '--big' in sys.argv
    os.makedirs(out, exist_ok=True)
    p = lambda name: os.path.join(out, name)
    write_3mf(p('chain40000.3mf'), threemf_chain(40000))
    write_3mf(p('placements2e17.3mf'), threemf_doubling(17))
    write_3mf(p('placements4M.3mf'), threemf_doubling(22))
    if big:
        threemf_inflating(p('inflate2GiB.3mf'), 2 << 30)
    threemf_inflating(p('inflate64MiB.3mf'), 64 << 20)  # read: 64 MiB is under the default 1 GiB
    with open(p('nested5000.csg'), 'w') as f:
        f.write('union() {\n' * 5000 + 'cube(size = [1, 1, 1]);\n' + '}\n' * 5000)
    with open(p('sphere_fn4000.csg'), 'w') as f:
        f.write('sphere($fn = 4000, $fa = 12, $fs = 2, r = 1);\n')
    with open(p('sphere_fn30000.csg'), 'w') as f:
        f.write('sphere($fn = 30000, $fa = 12, $fs = 2, r = 1);\n')
    with open(p('extrude_slices1e20.csg'), 'w') as f:
        f.write('linear_extrude(height = 1, center = false, convexity = 1, twist = 90, slices = 1e20, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n'
                'square(size = [1, 1], center = false);\n}\n')
    with open(p('nodes8000.gltf'), 'w') as f:
        f.write(gltf_nodes(8000, 80))
    with open(p('noview_1e8.gltf'), 'w') as f:
        f.write(gltf_no_view(10**8, False))
    with open(p('noview_indices3e8.gltf'), 'w') as f:
        f.write(gltf_no_view(3 * 10**8, True))
    os.makedirs(p('sub'), exist_ok=True)
    with open(p('sub/escape_zero.gltf'), 'w') as f:
        f.write(gltf_external('../../../../../../../../dev/zero', 1 << 40))
    with open(p('sub/escape_passwd.gltf'), 'w') as f:
        f.write(gltf_external('../../../../../../../../etc/passwd', 36))
    tri = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)
    with open(p('ext.mesh.bin'), 'wb') as f:
        f.write(tri)
    with open(p('ext.gltf'), 'w') as f:
        f.write(gltf_external('ext.mesh.bin', 36))
    with open(p('bezier30.bpt'), 'w') as f:
        f.write(bpt_patch(30))
    with open(p('l_prism.obj'), 'w') as f:
        f.write(obj_l_prism())
    with open(p('cube_1e-150.obj'), 'w') as f:
        f.write(cube_obj(1e-150))
    with open(p('cube_1e300.obj'), 'w') as f:
        f.write(cube_obj(1e300))


if __name__ == '__main__':
    main()
