// Part of the viewer page (before viewer.js): the one material of every mesh, a minimal diffuse
// shader lit by a sky/ground hemisphere and a sun, per vertex. It draws what three.js's Lambert
// material drew with these two lights, but a software WebGL renderer (SwiftShader, as in the
// browser test and on machines without a GPU) compiles a routine for every program and pipeline
// state on its first draw, and three.js's Lambert programs made that compile most of the time to the
// first frame (benchmarks/viewer/README.md). All meshes are InstancedMesh objects, so one program
// serves them all; the colour is a uniform.
var okrShadedMaterial = (function () {
  'use strict';

  var SKY_COLOR = [1.0, 1.0, 1.0];
  var GROUND_COLOR = [0x70 / 255, 0x70 / 255, 0x70 / 255];
  var HEMISPHERE_INTENSITY = 0.75;
  var SUN_INTENSITY = 0.55;
  var SUN_DIRECTION = [-0.4, -0.7, 1.0];  // towards the sun, world frame (z up); normalised below

  // Lighting in the world frame: the instance matrix, then the object's model matrix. Their
  // linear parts scale the unit shapes (boxes per axis, spheres and cylinders evenly in their
  // round directions), which keeps a face's normal direction, so normalising M n is exact here.
  var VERTEX_SHADER = [
    'uniform vec3 baseColor;',
    'uniform vec3 skyColor;',
    'uniform vec3 groundColor;',
    'uniform vec3 sunDirection;',
    'uniform float sunIntensity;',
    'varying vec3 vColor;',
    'void main() {',
    '  vec4 local = vec4(position, 1.0);',
    '  vec3 n = normal;',
    '#ifdef USE_INSTANCING',
    '  local = instanceMatrix * local;',
    '  n = mat3(instanceMatrix) * n;',
    '#endif',
    '  vec3 worldNormal = normalize(mat3(modelMatrix) * n);',
    '  vec3 light = mix(groundColor, skyColor, 0.5 * worldNormal.z + 0.5)',
    '      + sunIntensity * max(dot(worldNormal, sunDirection), 0.0) * vec3(1.0);',
    '  vColor = baseColor * light;',
    '  gl_Position = projectionMatrix * modelViewMatrix * local;',
    '}'].join('\n');
  var FRAGMENT_SHADER = [
    'uniform float opacity;',
    'varying vec3 vColor;',
    'void main() { gl_FragColor = vec4(vColor, opacity); }'].join('\n');

  function scaled(rgb, k) { return new THREE.Vector3(rgb[0] * k, rgb[1] * k, rgb[2] * k); }
  var sunDirection = new THREE.Vector3().fromArray(SUN_DIRECTION).normalize();

  /// A material of colour `color` (hex); `options.opacity` < 1 makes it translucent (drawn after
  /// the opaque ones, not writing depth).
  return function (color, options) {
    var opacity = options && options.opacity !== undefined ? options.opacity : 1;
    var c = new THREE.Color(color);
    var translucent = opacity < 1;
    return new THREE.ShaderMaterial({
      uniforms: {
        baseColor: { value: new THREE.Vector3(c.r, c.g, c.b) },
        skyColor: { value: scaled(SKY_COLOR, HEMISPHERE_INTENSITY) },
        groundColor: { value: scaled(GROUND_COLOR, HEMISPHERE_INTENSITY) },
        sunDirection: { value: sunDirection },
        sunIntensity: { value: SUN_INTENSITY },
        opacity: { value: opacity }
      },
      vertexShader: VERTEX_SHADER,
      fragmentShader: FRAGMENT_SHADER,
      transparent: translucent,
      depthWrite: !translucent
    });
  };
})();
