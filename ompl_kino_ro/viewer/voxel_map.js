// Part of the viewer page (before viewer.js): the drawing of a voxel map's merged boxes, which
// arrive as uint16 lattice boxes [i, j, k, ni, nj, nk] (view_scene_data.cpp). Boxes are shaded by
// the height band of their centre. Up to `cubeBudget` of them (the largest) are drawn as instanced
// cubes; the rest, all small, as one cloud of screen-facing squares of the box's size, which costs a
// vertex instead of twelve triangles a box: a scanned map can have half a million boxes, which a
// software renderer cannot draw as cubes in seconds.
var okrVoxelMap = (function () {
  'use strict';

  // Squares whose edge, in pixels, is the box size seen at its depth; flat colour.
  var POINT_VERTEX_SHADER = [
    'attribute float boxSize;',
    'attribute vec3 boxColor;',
    'uniform float pixelsPerUnitAtDepthOne;',
    'varying vec3 vColor;',
    'void main() {',
    '  vec4 mv = modelViewMatrix * vec4(position, 1.0);',
    '  gl_PointSize = max(1.5, boxSize * pixelsPerUnitAtDepthOne / max(-mv.z, 1e-6));',
    '  gl_Position = projectionMatrix * mv;',
    '  vColor = boxColor;',
    '}'].join('\n');
  var POINT_FRAGMENT_SHADER = 'varying vec3 vColor;\nvoid main() { gl_FragColor = vec4(vColor, 1.0); }';
  var POINT_SHADE = 0.9;  // squares are unlit: about the brightness of a lit cube face

  /// Adds the map to `scene`. `instanced(matrices, count, colour)` makes an InstancedMesh of unit
  /// cubes; `writeMatrix(m, offset, cx, cy, cz, sx, sy, sz, yaw)` fills one instance matrix.
  /// Returns {cubes, points, resize(heightPx, fovDeg)}; `points` is the THREE.Points or null.
  function draw(scene, vb, cells, zMin, zMax, bandColors, cubeBudget, instanced, writeMatrix) {
    var n = vb.count, r = vb.resolution, org = vb.origin, bands = bandColors.length;
    var dz = Math.max(zMax - zMin, 1e-9), k;
    var bandOf = new Uint8Array(n), volume = new Float64Array(n);
    for (k = 0; k < n; ++k) {
      var zc = org[2] + (cells[6 * k + 2] + cells[6 * k + 5] / 2) * r;
      bandOf[k] = Math.min(bands - 1, Math.max(0, Math.floor((zc - zMin) / dz * bands)));
      volume[k] = cells[6 * k + 3] * cells[6 * k + 4] * cells[6 * k + 5];
    }
    // The cubeBudget largest boxes are cubes (ties broken by order).
    var asCube = new Uint8Array(n).fill(1);
    if (n > cubeBudget) {
      var sorted = Float64Array.from(volume).sort();
      var threshold = sorted[n - cubeBudget], above = 0;
      for (k = 0; k < n; ++k) if (volume[k] > threshold) ++above;
      var ties = cubeBudget - above;
      for (k = 0; k < n; ++k) {
        if (volume[k] > threshold) continue;
        if (volume[k] === threshold && ties > 0) { --ties; continue; }
        asCube[k] = 0;
      }
    }
    var perBand = new Array(bands).fill(0), pointCount = 0;
    for (k = 0; k < n; ++k) {
      if (asCube[k]) perBand[bandOf[k]]++;
      else ++pointCount;
    }
    var centre = function (k, a) { return org[a] + (cells[6 * k + a] + cells[6 * k + 3 + a] / 2) * r; };
    var cubes = 0;
    for (var b = 0; b < bands; ++b) {
      if (perBand[b] === 0) continue;
      var m = new Float32Array(16 * perBand[b]), j = 0;
      for (k = 0; k < n; ++k) {
        if (!asCube[k] || bandOf[k] !== b) continue;
        writeMatrix(m, 16 * j++, centre(k, 0), centre(k, 1), centre(k, 2), cells[6 * k + 3] * r, cells[6 * k + 4] * r,
                    cells[6 * k + 5] * r, 0);
      }
      instanced(m, perBand[b], bandColors[b]);
      cubes += perBand[b];
    }
    var points = null, material = null;
    if (pointCount > 0) {
      var pos = new Float32Array(3 * pointCount), col = new Float32Array(3 * pointCount), size = new Float32Array(pointCount);
      var c = new THREE.Color(), p = 0;
      for (k = 0; k < n; ++k) {
        if (asCube[k]) continue;
        c.setHex(bandColors[bandOf[k]]).multiplyScalar(POINT_SHADE);
        for (var a = 0; a < 3; ++a) pos[3 * p + a] = centre(k, a);
        col[3 * p] = c.r; col[3 * p + 1] = c.g; col[3 * p + 2] = c.b;
        size[p] = Math.max(cells[6 * k + 3], cells[6 * k + 4], cells[6 * k + 5]) * r;
        ++p;
      }
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      g.setAttribute('boxColor', new THREE.BufferAttribute(col, 3));
      g.setAttribute('boxSize', new THREE.BufferAttribute(size, 1));
      material = new THREE.ShaderMaterial({ uniforms: { pixelsPerUnitAtDepthOne: { value: 1 } },
                                            vertexShader: POINT_VERTEX_SHADER, fragmentShader: POINT_FRAGMENT_SHADER });
      points = new THREE.Points(g, material);
      points.frustumCulled = false;
      scene.add(points);
    }
    return {
      cubes: cubes,
      points: points,
      resize: function (heightPx, fovDeg) {
        if (material) material.uniforms.pixelsPerUnitAtDepthOne.value = heightPx / (2 * Math.tan(fovDeg * Math.PI / 360));
      }
    };
  }
  return { draw: draw };
})();
