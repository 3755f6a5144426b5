// The replay page of `aiauv-sim view` (docs/replay.md). The scene (src/replay/replay_scene.cpp,
// written as JSON by src/replay/replay_html.cpp) holds per run the link bodies, the actuators,
// the tasks and, per frame, every link's pose, the thrusts and the task signals. This script
// builds a three.js scene of it and plays it back. Page parameters after '#', joined by '&':
// t=SECONDS (start time), play (start playing), speed=X, follow, zoom=F (the camera F times
// closer), hud=0 (only the clock), size=WxH (a fixed canvas size),
// probe (write the camera and state as JSON into #aiauv-probe after every redraw, for tests),
// bench=SECONDS (play two seconds, then that long, and write the frame times of the latter into
// #aiauv-probe), profile (with bench: time each part of every measured frame, the drawing of
// each part waited for, and add the medians and means to the result), aa=0|1 (antialiasing off or on; by default on unless the WebGL renders on
// the CPU), plain (the water surface drawn as a translucent plane, a reference for tests),
// hide=PART,... (leave drawn parts out), batch=N (a run's links drawn at most N at a time, as
// where the vertex uniforms hold fewer links than a robot has; for tests).
(function () {
  'use strict';
  var scene = JSON.parse(document.getElementById('aiauv-scene').textContent);
  var COLOURS = [0xe8782a, 0x2b8cd6, 0x3bb273, 0xc04fd0, 0xd6b12b, 0x20b8b0, 0xd64560, 0x8a8f98];
  var THRUST_COLOUR = 0xffd23a, TORQUE_COLOUR = 0xb070ff, SATURATED_COLOUR = 0xff2a2a;

  // ---- page parameters --------------------------------------------------------------------
  var params = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    if (!kv) return;
    var i = kv.indexOf('=');
    params[decodeURIComponent(i < 0 ? kv : kv.slice(0, i))] = i < 0 ? '' : decodeURIComponent(kv.slice(i + 1));
  });

  // ---- decoding ---------------------------------------------------------------------------
  function bytes(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a;
  }
  function f32(b64) { return new Float32Array(bytes(b64).buffer); }
  function f64(b64) { return new Float64Array(bytes(b64).buffer); }

  var runs = scene.runs.map(function (r, index) {
    r.index = index;
    r.colour = COLOURS[index % COLOURS.length];
    r.t = f64(r.time);
    r.pos = f32(r.position);
    r.quat = f32(r.quaternion);
    r.thr = f32(r.thrust);
    r.sat = bytes(r.saturated);
    r.tasks.forEach(function (task) {
      ['value', 'setpoint', 'reference', 'error'].forEach(function (k) { task[k] = f32(task[k]); });
    });
    return r;
  });
  var tStart = Math.min.apply(null, runs.map(function (r) { return r.t[0]; }));
  var tEnd = Math.max.apply(null, runs.map(function (r) { return r.t[r.t.length - 1]; }));

  // ---- renderer, camera, lights -------------------------------------------------------------
  var container = document.getElementById('view');
  // size=WxH fixes the canvas (tests: the probe's camera then matches the screenshot).
  var fixed = /^(\d+)x(\d+)$/.exec(params.size || '');
  function viewWidth() { return fixed ? Number(fixed[1]) : window.innerWidth; }
  function viewHeight() { return fixed ? Number(fixed[2]) : window.innerHeight; }
  // Antialiasing (4x multisampling) quadruples the pixels a software WebGL (Chromium's
  // SwiftShader, Mesa's llvmpipe) rasterises on the CPU: there it is off unless aa=1 asks for
  // it; with a GPU it is on unless aa=0. No stencil buffer (nothing uses it) and no preserved
  // drawing buffer (screenshots read the composited page): less memory to clear and copy.
  function makeRenderer(antialias) {
    return new THREE.WebGLRenderer({ antialias: antialias, stencil: false });
  }
  var renderer = makeRenderer(params.aa === '1');
  var softwareGL = /swiftshader|llvmpipe|softpipe|software|basic render/i.test(glRendererName(renderer.getContext()));
  if (params.aa === undefined && !softwareGL) {
    renderer.dispose();
    renderer.forceContextLoss();
    renderer = makeRenderer(true);
  }
  function glRendererName(gl) {
    var name = String(gl.getParameter(gl.RENDERER));
    if (/^webkit webgl$/i.test(name)) {  // Chromium names the real renderer only here
      var info = gl.getExtension('WEBGL_debug_renderer_info');
      if (info) name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL));
    }
    return name;
  }
  renderer.setPixelRatio(fixed ? 1 : window.devicePixelRatio || 1);
  renderer.setSize(viewWidth(), viewHeight());
  container.appendChild(renderer.domElement);
  var world = new THREE.Scene();
  var BACKGROUND = new THREE.Color(0x10202c);
  world.background = BACKGROUND.clone();
  var camera = new THREE.PerspectiveCamera(40, viewWidth() / viewHeight(), 0.01, 1e5);
  camera.up.set(0, 0, 1);
  var sky = new THREE.HemisphereLight(0xffffff, 0x303a44, 0.75);
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(0.4, -0.6, 1.0);
  [sky, sun].forEach(function (light) { light.layers.enableAll(); world.add(light); });

  // The parts of a frame that the profile mode times apart: each drawn part in its own layer
  // (the camera sees all layers, except while the profile mode draws one part at a time).
  var PARTS = ['water', 'grid', 'links', 'trail', 'tasks', 'arrows'];
  camera.layers.enableAll();
  var shownLayers = camera.layers.mask;
  function inPart(object, part) {
    var layer = 1 + PARTS.indexOf(part);
    object.traverse(function (o) { o.layers.set(layer); });
    return object;
  }

  // ---- bounds of everything that moves ------------------------------------------------------
  var lo = new THREE.Vector3(Infinity, Infinity, Infinity), hi = lo.clone().negate();
  var reach = 0.1;  // the largest link extent, m
  runs.forEach(function (r) {
    for (var i = 0; i < r.pos.length; i += 3) {
      lo.x = Math.min(lo.x, r.pos[i]); hi.x = Math.max(hi.x, r.pos[i]);
      lo.y = Math.min(lo.y, r.pos[i + 1]); hi.y = Math.max(hi.y, r.pos[i + 1]);
      lo.z = Math.min(lo.z, r.pos[i + 2]); hi.z = Math.max(hi.z, r.pos[i + 2]);
    }
    r.links.forEach(function (l) { reach = Math.max(reach, l.length, 2 * l.radius); });
  });
  lo.subScalar(reach); hi.addScalar(reach);
  var centre = lo.clone().add(hi).multiplyScalar(0.5);
  var radius = Math.max(hi.clone().sub(lo).length() * 0.5, 0.5);
  var size = 0;  // a robot's own size: scales arrows, markers and frames
  runs.forEach(function (r) {
    var s = 0;
    r.links.forEach(function (l) { s += Math.max(l.length, 2 * l.radius); });
    size = Math.max(size, s);
  });
  size = Math.max(size, 0.2);

  // Arrow lengths: the largest |input| of all runs (forces and torques apart) is 35 % of size.
  var peak = { force: 1e-12, torque: 1e-12 };
  runs.forEach(function (r) {
    var K = r.actuators.length;
    for (var i = 0; i < r.thr.length; ++i) {
      var kind = r.actuators[i % K].type === 'torque' ? 'torque' : 'force';
      peak[kind] = Math.max(peak[kind], Math.abs(r.thr[i]));
    }
  });

  // ---- ground grid and water surface --------------------------------------------------------
  // 24 cells of a round size (1, 2 or 5 times a power of ten) about a sixth of the runs' extent.
  var step = Math.pow(10, Math.floor(Math.log10(radius / 3)));
  step *= radius / 3 / step >= 5 ? 5 : radius / 3 / step >= 2 ? 2 : 1;
  var span = 24 * step;
  var grid = new THREE.GridHelper(span, 24, 0x4a6070, 0x2a3c48);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(Math.round(centre.x / step) * step, Math.round(centre.y / step) * step,
                    lo.z - 0.1 * radius);
  world.add(inPart(grid, 'grid'));
  var WATER = new THREE.Color(0x3a8fc0), WATER_OPACITY = 0.12;
  var surface = null;
  if (runs.some(function (r) { return r.liquid; })) {
    // No free surface is modelled: the plane marks z = 0, or lies just above a run that rises
    // higher, as a cue of where up is. It is drawn as a translucent plane only with the page
    // parameter 'plain' (a reference for tests); otherwise waterPass() gives the same picture
    // without rasterising the plane, which covers most of the view.
    surface = new THREE.Mesh(new THREE.PlaneBufferGeometry(span, span),
      new THREE.MeshBasicMaterial({ color: WATER, transparent: true, opacity: WATER_OPACITY,
                                    side: THREE.DoubleSide, depthWrite: false }));
    surface.position.set(grid.position.x, grid.position.y, Math.max(0, hi.z));
    surface.updateMatrixWorld();
    if (params.plain !== undefined) world.add(inPart(surface, 'water'));
  }

  // ---- per run: links, joints, actuators, trail, task ghosts --------------------------------
  function linkGeometry(l) {
    if (l.shape === 'sphere' || l.length < 1e-6) {
      return new THREE.SphereBufferGeometry(Math.max(l.radius, 0.01), 20, 14);
    }
    if (l.shape === 'box') {
      var g = new THREE.BoxBufferGeometry(l.length, 2 * l.radius, 2 * l.radius);
      g.translate(l.centre[0], l.centre[1], l.centre[2]);
      return g;
    }
    var c = new THREE.CylinderBufferGeometry(l.radius, l.radius, l.length, 28, 1);
    c.rotateZ(-Math.PI / 2);  // three's cylinders lie along y; ours along the link's x
    c.translate(l.length / 2, 0, 0);
    return c;
  }
  // Things of a run that move apart but look alike (its arrows, its task frames) are each one
  // object whose vertices the page writes every frame: a software WebGL pays for every draw
  // (about 0.1 ms in SwiftShader), and a few hundred vertices written cost far less.
  function dynamic(vertices, object) {
    var g = object.geometry;
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * vertices), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * vertices), 3));
    g.setDrawRange(0, 0);
    object.frustumCulled = false;  // its bounds change every frame
    return object;
  }
  // Frames (x red, y green, z blue), 6 vertices each: n of them in one line object.
  var AXIS_COLOURS = [1, .25, .25, 1, .25, .25, .3, 1, .3, .3, 1, .3, .35, .55, 1, .35, .55, 1];
  function frames(n, opacity) {
    var object = dynamic(6 * n, new THREE.LineSegments(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors, transparent: opacity < 1,
                                    opacity: opacity, depthTest: opacity >= 1 })));
    var colour = object.geometry.getAttribute('color').array;
    for (var i = 0; i < n; ++i) colour.set(AXIS_COLOURS, 18 * i);
    object.geometry.setDrawRange(0, 6 * n);
    return object;
  }
  var axis = new THREE.Vector3();
  function writeFrame(object, i, position, quaternion, length) {
    var a = object.geometry.getAttribute('position').array, o = 18 * i;
    for (var c = 0; c < 3; ++c) {
      axis.set(c === 0 ? length : 0, c === 1 ? length : 0, c === 2 ? length : 0).applyQuaternion(quaternion);
      a[o + 6 * c] = position.x; a[o + 6 * c + 1] = position.y; a[o + 6 * c + 2] = position.z;
      a[o + 6 * c + 3] = position.x + axis.x; a[o + 6 * c + 4] = position.y + axis.y;
      a[o + 6 * c + 5] = position.z + axis.z;
    }
    object.geometry.getAttribute('position').needsUpdate = true;
  }
  // Arrows as three's ArrowHelper draws them (a line, then a cone of 5 sides to the tip), all of
  // a run's in two objects: the shafts (2 vertices each) and the heads (10 triangles each).
  var CONE_SIDES = 5;
  var arrowColour = new THREE.Color(), side = new THREE.Vector3(), across = new THREE.Vector3();
  function writeArrow(shafts, heads, q, origin, dir, length, headLength, headWidth, hex) {
    var sp = shafts.geometry.getAttribute('position').array, sc = shafts.geometry.getAttribute('color').array;
    var hp = heads.geometry.getAttribute('position').array, hc = heads.geometry.getAttribute('color').array;
    var bx = origin.x + dir.x * (length - headLength), by = origin.y + dir.y * (length - headLength);
    var bz = origin.z + dir.z * (length - headLength);
    var tx = origin.x + dir.x * length, ty = origin.y + dir.y * length, tz = origin.z + dir.z * length;
    arrowColour.setHex(hex);
    sp[6 * q] = origin.x; sp[6 * q + 1] = origin.y; sp[6 * q + 2] = origin.z;
    sp[6 * q + 3] = bx; sp[6 * q + 4] = by; sp[6 * q + 5] = bz;
    arrowColour.toArray(sc, 6 * q); arrowColour.toArray(sc, 6 * q + 3);
    side.set(Math.abs(dir.x) < 0.9 ? 1 : 0, Math.abs(dir.x) < 0.9 ? 0 : 1, 0).cross(dir).normalize();
    across.crossVectors(dir, side);
    var radius = 0.5 * headWidth, o = 3 * 6 * CONE_SIDES * q;
    function rim(k, out) {
      var th = 2 * Math.PI * k / CONE_SIDES, c = radius * Math.cos(th), s = radius * Math.sin(th);
      hp[out] = bx + c * side.x + s * across.x; hp[out + 1] = by + c * side.y + s * across.y;
      hp[out + 2] = bz + c * side.z + s * across.z;
    }
    for (var k = 0; k < CONE_SIDES; ++k, o += 18) {
      hp[o] = tx; hp[o + 1] = ty; hp[o + 2] = tz; rim(k, o + 3); rim(k + 1, o + 6);
      hp[o + 9] = bx; hp[o + 10] = by; hp[o + 11] = bz; rim(k + 1, o + 12); rim(k, o + 15);
      for (var v = 0; v < 6; ++v) arrowColour.toArray(hc, o + 3 * v);
    }
  }

  // Indexed geometries into one, each part in its colour and with the index of its link (the
  // vertex shader places it with that link's pose, see skin()).
  function merge(parts) {
    var n = 0, m = 0, v = 0, k = 0;
    parts.forEach(function (p) { n += p.geometry.getAttribute('position').count; m += p.geometry.index.count; });
    var position = new Float32Array(3 * n), normal = new Float32Array(3 * n), colour = new Float32Array(3 * n);
    var link = new Float32Array(n), index = n > 65535 ? new Uint32Array(m) : new Uint16Array(m);
    parts.forEach(function (p) {
      var g = p.geometry, count = g.getAttribute('position').count, ix = g.index.array;
      position.set(g.getAttribute('position').array, 3 * v);
      normal.set(g.getAttribute('normal').array, 3 * v);
      for (var i = 0; i < count; ++i) p.colour.toArray(colour, 3 * (v + i));
      link.fill(p.link, v, v + count);
      for (var j = 0; j < ix.length; ++j) index[k + j] = ix[j] + v;
      v += count; k += ix.length;
    });
    var out = new THREE.BufferGeometry();
    out.setAttribute('position', new THREE.BufferAttribute(position, 3));
    out.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
    out.setAttribute('color', new THREE.BufferAttribute(colour, 3));
    out.setAttribute('linkIndex', new THREE.BufferAttribute(link, 1));
    out.setIndex(new THREE.BufferAttribute(index, 1));
    return out;
  }
  function mergeLines(parts) {  // line geometries (not indexed) into one, with their link index
    var n = 0, v = 0;
    parts.forEach(function (p) { n += p.geometry.getAttribute('position').count; });
    var position = new Float32Array(3 * n), link = new Float32Array(n);
    parts.forEach(function (p) {
      var count = p.geometry.getAttribute('position').count;
      position.set(p.geometry.getAttribute('position').array, 3 * v);
      link.fill(p.link, v, v + count);
      v += count;
    });
    var out = new THREE.BufferGeometry();
    out.setAttribute('position', new THREE.BufferAttribute(position, 3));
    out.setAttribute('linkIndex', new THREE.BufferAttribute(link, 1));
    return out;
  }
  var JOINT_COLOUR = new THREE.Color(0x2b2f33);
  // A joint's sphere (radius at most 0.75 of its link's) where its link's body is a cylinder:
  // the half on the link's side (x >= 0) lies inside that cylinder, which moves with it, and is
  // never seen; its triangles go (a software WebGL shades every vertex of every triangle:
  // the joints were half of a paper run's link vertices).
  function hideInside(sphere) {
    var x = sphere.getAttribute('position').array, ix = sphere.index.array, kept = [];
    var inside = -1e-6 * sphere.parameters.radius;
    for (var t = 0; t < ix.length; t += 3) {
      if (Math.min(x[3 * ix[t]], x[3 * ix[t + 1]], x[3 * ix[t + 2]]) < inside) kept.push(ix[t], ix[t + 1], ix[t + 2]);
    }
    sphere.setIndex(kept);
  }

  // All links of a run are drawn in one draw (a software WebGL pays about 0.1 ms for each): one
  // buffer holds every link's body in the link's own frame, each vertex with its link's index,
  // and the vertex shader turns and moves it by that link's pose, a unit quaternion and a
  // position per link in two uniform arrays (a skinned mesh with one bone per vertex; the
  // position's fourth component scales the link, 0 for a pose that is not finite). A robot
  // with more links than the vertex uniforms hold (WebGL guarantees 128 vectors; three.js's own
  // uniforms take fewer than 64) is drawn in batches of that many; batch=N (a page parameter, for
  // tests) makes them smaller. The size of the arrays is the same for every run, so that every
  // run's links share one shader program.
  var LINKS_PER_DRAW = Math.max(1, Math.min(Math.floor((renderer.capabilities.maxVertexUniforms - 64) / 2),
                                            Number(params.batch) || Infinity,
                                            Math.max.apply(null, runs.map(function (r) { return r.links.length; }))));
  function skin(shader, poses) {
    shader.uniforms.linkTurn = poses.turn;
    shader.uniforms.linkAt = poses.at;
    var turned = 'turned(linkTurn[int(linkIndex + 0.5)], ';
    shader.vertexShader = ['attribute float linkIndex;', 'uniform vec4 linkTurn[AIAUV_LINKS];',
      'uniform vec4 linkAt[AIAUV_LINKS];',
      'vec3 turned(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }',
      ''].join('\n') + shader.vertexShader
      .replace('#include <beginnormal_vertex>',
               '#include <beginnormal_vertex>\n  objectNormal = ' + turned + 'objectNormal);')
      .replace('#include <begin_vertex>', '#include <begin_vertex>\n  vec4 linkPlace = linkAt[int(linkIndex + 0.5)];\n' +
               '  transformed = linkPlace.w * ' + turned + 'transformed) + linkPlace.xyz;');
  }
  // Every material's onBeforeCompile (called with the material as this): the links' skinning
  // where the material has link poses, the water tint where the surface is drawn by waterPass().
  // three.js r111 tells programs apart by this function's text and the material's defines: a
  // skinned material has the define AIAUV_LINKS.
  function patchShader(shader) {
    if (this.userData.linkPoses) skin(shader, this.userData.linkPoses);
    if (seenThrough) throughWater(shader);
  }
  function skinned(material, poses) {
    material.defines = { AIAUV_LINKS: LINKS_PER_DRAW };
    material.userData.linkPoses = poses;
    material.onBeforeCompile = patchShader;
    return material;
  }
  // The samples of a run's base link path that a polyline needs to stay within tol of all of
  // them (Douglas-Peucker, distances to segments): their indices, first and last included.
  function simplify(r, tol) {
    var n = r.t.length, L = r.links.length, keep = new Uint8Array(n), stack = [0, n - 1];
    function at(k, c) { return r.pos[(k * L + r.base_link) * 3 + c]; }
    keep[0] = keep[n - 1] = 1;
    while (stack.length) {
      var b = stack.pop(), a = stack.pop(), worst = -1, far = tol * tol;
      var ux = at(b, 0) - at(a, 0), uy = at(b, 1) - at(a, 1), uz = at(b, 2) - at(a, 2);
      var uu = ux * ux + uy * uy + uz * uz;
      for (var k = a + 1; k < b; ++k) {
        var dx = at(k, 0) - at(a, 0), dy = at(k, 1) - at(a, 1), dz = at(k, 2) - at(a, 2);
        var f = uu > 0 ? Math.max(0, Math.min(1, (dx * ux + dy * uy + dz * uz) / uu)) : 0;
        var ex = dx - f * ux, ey = dy - f * uy, ez = dz - f * uz, d = ex * ex + ey * ey + ez * ez;
        if (d > far) { far = d; worst = k; }
      }
      if (worst >= 0) { keep[worst] = 1; stack.push(a, worst, worst, b); }
    }
    var out = [];
    for (var i = 0; i < n; ++i) if (keep[i]) out.push(i);
    return out;
  }

  runs.forEach(function (r) {
    var colour = new THREE.Color(r.colour);
    var dry = colour.clone().lerp(new THREE.Color(0xffffff), 0.45);
    // The links' bodies (body, stripe and joint in their vertex colours) in batches of
    // LINKS_PER_DRAW links, each batch one mesh and, if it has links out of the fluid, one line
    // object of their edges; each batch's link poses are written into its uniforms every frame.
    var parts = [], edges = [];
    r.linkObjects = r.links.map(function () {
      return { position: new THREE.Vector3(), quaternion: new THREE.Quaternion() };
    });
    r.linkBatches = [];
    r.links.forEach(function (l, i) {
      var body = linkGeometry(l), b = i % LINKS_PER_DRAW;
      parts.push({ geometry: body, colour: l.in_fluid ? colour : dry, link: b });
      if (l.shape === 'cylinder' && l.length >= 1e-6) {  // a dorsal stripe along +z shows roll
        var stripe = new THREE.BoxBufferGeometry(0.9 * l.length, 0.5 * l.radius, 0.3 * l.radius);
        stripe.translate(l.length / 2, 0, l.radius);
        parts.push({ geometry: stripe, colour: colour.clone().multiplyScalar(0.55), link: b });
      }
      if (l.parent >= 0) {  // the joint: a dark sphere at the child link's origin, mostly inside
        var rj = 0.75 * Math.max(Math.min(l.radius, r.links[l.parent].radius), 0.004);
        var joint = new THREE.SphereBufferGeometry(rj, 12, 8);
        if (l.shape === 'cylinder' && l.length >= rj) hideInside(joint);
        parts.push({ geometry: joint, colour: JOINT_COLOUR, link: b });
      }
      if (!l.in_fluid) {  // out of the fluid: a lighter body with its edges drawn
        edges.push({ geometry: new THREE.EdgesGeometry(body, 30), link: b });
      }
      if (b === LINKS_PER_DRAW - 1 || i === r.links.length - 1) {
        var poses = { first: i - b, count: b + 1,
                      turn: { value: new Float32Array(4 * LINKS_PER_DRAW) },
                      at: { value: new Float32Array(4 * LINKS_PER_DRAW) } };
        if (edges.length) {
          var lines = new THREE.LineSegments(mergeLines(edges),
            skinned(new THREE.LineBasicMaterial({ color: 0x202020 }), poses));
          lines.frustumCulled = false;  // its bounds are the links' poses
          lines.renderOrder = 1;  // after the bodies: an edge wins where its depth equals theirs
          world.add(inPart(lines, 'links'));
        }
        var mesh = new THREE.Mesh(merge(parts),
          skinned(new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors }), poses));
        mesh.frustumCulled = false;
        world.add(inPart(mesh, 'links'));
        r.linkBatches.push(poses);
        parts = []; edges = [];
      }
    });
    var K = r.actuators.length;
    r.arrowShafts = dynamic(2 * K, new THREE.LineSegments(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors })));
    r.arrowHeads = dynamic(6 * CONE_SIDES * K, new THREE.Mesh(new THREE.BufferGeometry(),
      new THREE.MeshBasicMaterial({ vertexColors: THREE.VertexColors, side: THREE.DoubleSide })));
    world.add(inPart(r.arrowShafts, 'arrows')); world.add(inPart(r.arrowHeads, 'arrows'));
    // The base link's path: the whole of it faint, the part up to now bright. Drawn through
    // the samples it cannot be told from (within 1e-5 of the robot's size): a few hundred
    // instead of thousands, each a line a software WebGL rasterises.
    var n = r.t.length, L = r.links.length, kept = simplify(r, 1e-5 * size), m = kept.length;
    var path = new Float32Array(3 * m);
    kept.forEach(function (k, j) {
      for (var c = 0; c < 3; ++c) path[3 * j + c] = r.pos[(k * L + r.base_link) * 3 + c];
    });
    r.trailUpTo = new Int32Array(n);  // how many kept samples lie at or before each sample
    for (var k = 0, j = 0; k < n; ++k) { while (j < m && kept[j] <= k) ++j; r.trailUpTo[k] = j; }
    var full = new THREE.BufferGeometry();
    full.setAttribute('position', new THREE.BufferAttribute(path, 3));
    r.trailAll = new THREE.Line(full, new THREE.LineBasicMaterial({ color: r.colour, transparent: true,
                                                                    opacity: 0.25 }));
    var done = new THREE.BufferGeometry();  // the kept samples up to now, then the current one
    done.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * (m + 1)), 3));
    done.getAttribute('position').array.set(path);
    r.trailDone = new THREE.Line(done, new THREE.LineBasicMaterial({ color: r.colour }));
    r.trailPath = path; r.trailSample = -1;
    world.add(inPart(r.trailAll, 'trail')); world.add(inPart(r.trailDone, 'trail'));
    // Link tasks: the filtered reference as a ghost frame, the raw set-point as a marker,
    // the link's own frame beside them; the run's ghost frames are one object, its own ones
    // another.
    r.linkTasks = r.tasks.filter(function (task) { return task.link >= 0; });
    r.ownFrames = frames(r.linkTasks.length, 1);
    r.ghostFrames = frames(r.linkTasks.length, 0.55);
    world.add(inPart(r.ownFrames, 'tasks')); world.add(inPart(r.ghostFrames, 'tasks'));
    r.tasks.forEach(function (task) {
      if (task.link < 0) return;
      task.pos = [-1, -1, -1]; task.ang = [-1, -1, -1];
      task.components.forEach(function (name, i) {
        var p = ['x', 'y', 'z'].indexOf(name), a = ['roll', 'pitch', 'yaw'].indexOf(name);
        if (p >= 0) task.pos[p] = i;
        if (a >= 0) task.ang[a] = i;
      });
      if (task.pos.some(function (i) { return i >= 0; })) {
        task.marker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.02 * size, 12, 8),
          new THREE.MeshBasicMaterial({ color: 0xffffff, wireframe: true }));
        world.add(inPart(task.marker, 'tasks'));
      }
    });
  });

  // ---- the water surface without rasterising the plane -------------------------------------
  // A translucent plane across most of the view costs a software WebGL as much as the rest of
  // the scene. The same picture, cheaply: where the plane lies on screen the background is
  // mixed with the water colour (by the clear colour, or by a few triangles in screen space,
  // whichever covers less), and every material mixes its colour with the water colour where
  // the line of sight to it crosses the plane.
  var waterScreen = null, waterCamera = [], waterCover = 0, seenThrough = null;
  var MIXED = BACKGROUND.clone().lerp(WATER, WATER_OPACITY);
  if (surface && params.plain === undefined) {
    var screenGeometry = new THREE.BufferGeometry();
    screenGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * 96), 3));
    waterScreen = new THREE.Mesh(screenGeometry, new THREE.ShaderMaterial({
      uniforms: { colour: { value: new THREE.Color() } },
      vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: 'uniform vec3 colour;\nvoid main() { gl_FragColor = vec4(colour, 1.0); }',
      depthTest: false, depthWrite: false }));
    waterScreen.frustumCulled = false;
    waterScreen.renderOrder = -1;  // first: the scene draws over it
    world.add(inPart(waterScreen, 'water'));
    seenThrough = {  // shared by every material
      waterEye: { value: new THREE.Vector3() },
      waterPlane: { value: new THREE.Vector4(surface.position.x, surface.position.y, surface.position.z, span / 2) },
      waterColour: { value: WATER.clone() }, waterOpacity: { value: WATER_OPACITY } };
    world.traverse(function (o) {
      if (o.material && o !== waterScreen) o.material.onBeforeCompile = patchShader;
    });
  }
  // A fragment seen through the plane (the line of sight from the eye crosses the plane's
  // square before reaching it) becomes (1 - a) colour + a water, as under a plane blended
  // over it with opacity a; translucent fragments so mixed blend to the same.
  function throughWater(shader) {
    for (var name in seenThrough) shader.uniforms[name] = seenThrough[name];
    shader.vertexShader = 'varying vec3 vWaterPoint;\n' + shader.vertexShader.replace(
      '#include <project_vertex>',
      '#include <project_vertex>\n  vWaterPoint = (modelMatrix * vec4(transformed, 1.0)).xyz;');
    shader.fragmentShader = [
      'uniform vec3 waterEye;', 'uniform vec4 waterPlane;', 'uniform vec3 waterColour;',
      'uniform float waterOpacity;', 'varying vec3 vWaterPoint;', ''].join('\n') +
      shader.fragmentShader.replace('#include <fog_fragment>', [
        '#include <fog_fragment>',
        '  float waterDz = vWaterPoint.z - waterEye.z;',
        '  float waterS = abs(waterDz) > 1e-9 ? (waterPlane.z - waterEye.z) / waterDz : -1.0;',
        '  vec2 waterHit = abs(waterEye.xy + waterS * (vWaterPoint.xy - waterEye.xy) - waterPlane.xy);',
        '  float waterThrough = step(0.0, waterS) * step(waterS, 1.0) *',
        '                       step(waterHit.x, waterPlane.w) * step(waterHit.y, waterPlane.w);',
        '  gl_FragColor.rgb = mix(gl_FragColor.rgb, waterColour, waterOpacity * waterThrough);'].join('\n'));
  }
  function clip(poly, dist) {  // the part of a convex polygon where dist(point) >= 0
    var out = [];
    for (var i = 0; i < poly.length; ++i) {
      var a = poly[i], b = poly[(i + 1) % poly.length], da = dist(a), db = dist(b);
      if (da >= 0) out.push(a);
      if ((da >= 0) !== (db >= 0)) {
        var t = da / (da - db);
        out.push(a.map(function (v, k) { return v + t * (b[k] - v); }));
      }
    }
    return out;
  }
  var SCREEN = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
  var projView = new THREE.Matrix4(), corner = new THREE.Vector4();
  function waterPass() {
    if (!waterScreen) return;
    projView.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    var key = projView.elements;
    if (waterCamera.length && key.every(function (v, i) { return v === waterCamera[i]; })) return;
    waterCamera = key.slice();
    // The plane's corners in clip space, clipped by the near and far planes, then on screen.
    var h = span / 2, x0 = surface.position.x, y0 = surface.position.y, z0 = surface.position.z;
    var poly = [[-h, -h], [h, -h], [h, h], [-h, h]].map(function (c) {
      corner.set(x0 + c[0], y0 + c[1], z0, 1).applyMatrix4(projView);
      return [corner.x, corner.y, corner.z, corner.w];
    });
    poly = clip(clip(poly, function (p) { return p[3] + p[2]; }), function (p) { return p[3] - p[2]; });
    poly = poly.map(function (p) { return [p[0] / p[3], p[1] / p[3]]; });
    [[1, 0], [-1, 0], [0, 1], [0, -1]].forEach(function (n) {
      poly = clip(poly, function (p) { return 1 + n[0] * p[0] + n[1] * p[1]; });
    });
    var twice = 0;  // twice the polygon's signed area; the screen's is 4
    for (var i = 0; i < poly.length; ++i) {
      var a = poly[i], b = poly[(i + 1) % poly.length];
      twice += a[0] * b[1] - b[0] * a[1];
    }
    if (twice < 0) { poly.reverse(); twice = -twice; }
    var cover = waterCover = poly.length >= 3 ? twice / 8 : 0, triangles = [];
    function fan(q) { for (var k = 2; k < q.length; ++k) triangles.push(q[0], q[k - 1], q[k]); }
    world.background.copy(cover > 0.5 ? MIXED : BACKGROUND);
    waterScreen.material.uniforms.colour.value.copy(cover > 0.5 ? BACKGROUND : MIXED);
    if (cover > 0.5) {  // the rest of the view: the union of the outer sides of the edges
      poly.forEach(function (a, i) {
        var b = poly[(i + 1) % poly.length];
        fan(clip(SCREEN, function (p) { return (b[1] - a[1]) * (p[0] - a[0]) - (b[0] - a[0]) * (p[1] - a[1]); }));
      });
    } else if (cover > 0) {
      fan(poly);
    }
    var positions = screenGeometry.getAttribute('position'), n = Math.min(triangles.length, positions.count);
    for (var v = 0; v < n; ++v) positions.setXYZ(v, triangles[v][0], triangles[v][1], 0);
    positions.needsUpdate = true;
    screenGeometry.setDrawRange(0, n - n % 3);
    seenThrough.waterEye.value.copy(camera.position);
  }

  // ---- state at a time --------------------------------------------------------------------
  function frameAt(r, t) {  // the sample at or before t and the fraction to the next
    var t0 = r.t, n = t0.length;
    if (t <= t0[0]) return { k: 0, f: 0 };
    if (t >= t0[n - 1]) return { k: n - 1, f: 0 };
    var a = 0, b = n - 1;
    while (b - a > 1) { var m = (a + b) >> 1; if (t0[m] <= t) a = m; else b = m; }
    return { k: a, f: (t - t0[a]) / (t0[b] - t0[a]) };
  }
  var qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  function linkPose(r, at, i, position, quaternion) {
    var L = r.links.length, k = at.k, k1 = Math.min(k + 1, r.t.length - 1), f = at.f;
    var p = r.pos, q = r.quat, i0 = (k * L + i) * 3, i1 = (k1 * L + i) * 3;
    position.set(p[i0] + f * (p[i1] - p[i0]), p[i0 + 1] + f * (p[i1 + 1] - p[i0 + 1]),
                 p[i0 + 2] + f * (p[i1 + 2] - p[i0 + 2]));
    var j0 = (k * L + i) * 4, j1 = (k1 * L + i) * 4;
    qa.set(q[j0 + 1], q[j0 + 2], q[j0 + 3], q[j0]);
    qb.set(q[j1 + 1], q[j1 + 2], q[j1 + 3], q[j1]);
    THREE.Quaternion.slerp(qa.normalize(), qb.normalize(), quaternion, f);
  }
  function sample(array, width, at, c) {
    var k1 = Math.min(at.k + 1, array.length / width - 1);
    var a = array[at.k * width + c], b = array[k1 * width + c];
    return a + at.f * (b - a);
  }

  var now = tStart;
  var show = { trail: true, thrust: true, ghosts: true };
  // Scratch objects: update() runs every frame and allocates nothing.
  var euler = new THREE.Euler(0, 0, 0, 'ZYX'), refEuler = new THREE.Euler(0, 0, 0, 'ZYX');
  var dir = new THREE.Vector3(), origin = new THREE.Vector3();
  var ghostAt = new THREE.Vector3(), ghostTurn = new THREE.Quaternion();
  var ref = [0, 0, 0, 0, 0, 0], set = [0, 0, 0];
  function update() {
    runs.forEach(function (r) {
      var at = frameAt(r, now);
      r.at = at;
      r.linkObjects.forEach(function (g, i) { linkPose(r, at, i, g.position, g.quaternion); });
      r.linkBatches.forEach(function (poses) {
        var turn = poses.turn.value, place = poses.at.value;
        for (var b = 0; b < poses.count; ++b) {
          var p = r.linkObjects[poses.first + b].position, q = r.linkObjects[poses.first + b].quaternion;
          if (isFinite(p.x + p.y + p.z + q.x + q.y + q.z + q.w)) {
            turn[4 * b] = q.x; turn[4 * b + 1] = q.y; turn[4 * b + 2] = q.z; turn[4 * b + 3] = q.w;
            place[4 * b] = p.x; place[4 * b + 1] = p.y; place[4 * b + 2] = p.z; place[4 * b + 3] = 1;
          } else {  // as a pose of NaNs did: nothing drawn (the link shrunk to a point)
            turn.fill(0, 4 * b, 4 * b + 4);
            place.fill(0, 4 * b, 4 * b + 4);
          }
        }
      });
      var drawn = 0;  // arrows written, the visible ones first
      r.actuators.forEach(function (a, j) {
        var link = r.linkObjects[a.link], K = r.actuators.length;
        var u = sample(r.thr, K, at, j);
        var mag = Math.abs(u) / peak[a.type === 'torque' ? 'torque' : 'force'];
        if (!show.thrust || !(mag > 1e-3)) return;
        dir.fromArray(a.direction).applyQuaternion(link.quaternion);
        if (u < 0) dir.negate();
        origin.fromArray(a.position).applyQuaternion(link.quaternion).add(link.position);
        var len = 0.35 * size * mag;
        var hex = r.sat[at.k * K + j] ? SATURATED_COLOUR : a.type === 'torque' ? TORQUE_COLOUR : THRUST_COLOUR;
        writeArrow(r.arrowShafts, r.arrowHeads, drawn++, origin, dir, Math.max(len, 1e-4),
                   Math.min(0.25 * len, 0.06 * size), Math.min(0.12 * len, 0.03 * size), hex);
      });
      r.arrowShafts.geometry.setDrawRange(0, 2 * drawn);
      r.arrowHeads.geometry.setDrawRange(0, 6 * CONE_SIDES * drawn);
      [r.arrowShafts, r.arrowHeads].forEach(function (o) {
        o.geometry.getAttribute('position').needsUpdate = o.geometry.getAttribute('color').needsUpdate = true;
      });
      r.trailAll.visible = r.trailDone.visible = show.trail;
      if (r.trailSample !== at.k) {  // the current sample after the kept ones before it
        var line = r.trailDone.geometry.getAttribute('position'), c = r.trailUpTo[at.k];
        if (r.trailSample >= 0) {
          var old = r.trailUpTo[r.trailSample];
          for (var i = 0; i < 3 && 3 * old < r.trailPath.length; ++i) line.array[3 * old + i] = r.trailPath[3 * old + i];
        }
        for (var d = 0; d < 3; ++d) line.array[3 * c + d] = r.pos[(at.k * r.links.length + r.base_link) * 3 + d];
        line.needsUpdate = true;
        r.trailDone.geometry.setDrawRange(0, c + 1);
        r.trailSample = at.k;
      }
      r.ownFrames.visible = r.ghostFrames.visible = show.ghosts;
      r.linkTasks.forEach(function (task, i) {
        var link = r.linkObjects[task.link], m = task.components.length;
        writeFrame(r.ownFrames, i, link.position, link.quaternion, 0.22 * size);
        euler.setFromQuaternion(link.quaternion, 'ZYX');
        ref[0] = set[0] = link.position.x; ref[1] = set[1] = link.position.y;
        ref[2] = set[2] = link.position.z;
        ref[3] = euler.x; ref[4] = euler.y; ref[5] = euler.z;
        for (var c = 0; c < 3; ++c) {
          if (task.pos[c] >= 0) {
            ref[c] = sample(task.reference, m, at, task.pos[c]);
            set[c] = sample(task.setpoint, m, at, task.pos[c]);
          }
          if (task.ang[c] >= 0) ref[3 + c] = sample(task.reference, m, at, task.ang[c]);
        }
        ghostAt.set(ref[0], ref[1], ref[2]);
        ghostTurn.setFromEuler(refEuler.set(ref[3], ref[4], ref[5], 'ZYX'));
        writeFrame(r.ghostFrames, i, ghostAt, ghostTurn, 0.3 * size);
        if (task.marker) {
          task.marker.position.set(set[0], set[1], set[2]);
          task.marker.visible = show.ghosts && isFinite(set[0] + set[1] + set[2]);
        }
      });
    });
    if (follow.checked) {
      var r0 = runs[0], b = r0.linkObjects[r0.base_link].position;
      orbit.target.copy(b);
    }
    placeCamera();
  }
  // While playing, the text and the slider change at most 10 times a second, the slider only
  // when its thumb moves by a pixel: a change makes the browser lay out and rasterise that
  // part of its panel again, in a software WebGL on the CPU. Paused, they follow every change.
  function text() {
    var ms = performance.now();
    if (playing && ms - hudWritten < 100) return;
    hudWritten = ms;
    if (!sliderMoved) {
      var fraction = (now - tStart) / Math.max(tEnd - tStart, 1e-9);
      var pixel = Math.round(fraction * sliderPixels);
      if (!playing || pixel !== sliderPixel) {
        sliderPixel = pixel;
        slider.value = String(Math.round(fraction * 100000));
      }
    }
    hud();
  }
  var hudWritten = -Infinity, sliderMoved = false, sliderPixel = -1, sliderPixels = 0;

  // ---- camera: orbit about a target, follow -------------------------------------------------
  var orbit = { target: centre.clone(), distance: 1, azimuth: -1.05, elevation: 0.42 };
  function home() {
    orbit.target.copy(centre);
    orbit.distance = 0.95 * radius / Math.tan(THREE.Math.degToRad(camera.fov / 2)) *
                     Math.max(1, 1 / camera.aspect);
    orbit.azimuth = -1.05; orbit.elevation = 0.42;
  }
  function placeCamera() {
    var ce = Math.cos(orbit.elevation);
    camera.position.set(orbit.target.x + orbit.distance * ce * Math.cos(orbit.azimuth),
                        orbit.target.y + orbit.distance * ce * Math.sin(orbit.azimuth),
                        orbit.target.z + orbit.distance * Math.sin(orbit.elevation));
    camera.near = Math.max(orbit.distance / 1000, 1e-3);
    camera.far = orbit.distance * 20 + span * 2;
    camera.updateProjectionMatrix();
    camera.lookAt(orbit.target);
    camera.updateMatrixWorld();
  }
  home();
  var drag = null;
  renderer.domElement.addEventListener('pointerdown', function (e) {
    drag = { x: e.clientX, y: e.clientY, pan: e.button !== 0 || e.shiftKey };
    renderer.domElement.setPointerCapture(e.pointerId);
  });
  renderer.domElement.addEventListener('pointerup', function () { drag = null; });
  renderer.domElement.addEventListener('contextmenu', function (e) { e.preventDefault(); });
  renderer.domElement.addEventListener('pointermove', function (e) {
    if (!drag) return;
    var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) {
      var s = orbit.distance * 2 * Math.tan(THREE.Math.degToRad(camera.fov / 2)) / window.innerHeight;
      var right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
      var up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      orbit.target.addScaledVector(right, -dx * s).addScaledVector(up, dy * s);
    } else {
      orbit.azimuth -= dx * 0.008;
      orbit.elevation = Math.max(-1.5, Math.min(1.5, orbit.elevation + dy * 0.008));
    }
    redraw();
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    e.preventDefault();
    orbit.distance *= Math.exp(e.deltaY * 0.001);
    redraw();
  }, { passive: false });

  // ---- text ---------------------------------------------------------------------------------
  function esc(s) {
    return String(s).replace(/[&<>"]/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c];
    });
  }
  function hex(c) { return '#' + ('000000' + c.toString(16)).slice(-6); }
  function fmt(v, unit) {
    if (!isFinite(v)) return '–';
    if (unit === 'rad') return (v * 180 / Math.PI).toFixed(2) + '°';
    return v.toFixed(unit === 'm' ? 3 : 3) + (unit ? ' ' + unit : '');
  }
  function statusLine(r) {
    if (r.status === 'completed') return 'completed, ' + r.end_time.toFixed(2) + ' s';
    var why = r.message.length > 60 ? r.message.slice(0, 57) + '...' : r.message;
    return '<span class="bad" title="' + esc(r.message) + '">' + esc(r.status) + ' at t = ' +
           r.end_time.toFixed(3) + ' s' + (why ? ': ' + esc(why) : '') + '</span>';
  }
  var hudEl = document.getElementById('hud'), clockEl = document.getElementById('clock');
  var endedEl = document.getElementById('ended');
  document.getElementById('legend').innerHTML =
    (runs.some(function (r) { return r.tasks.some(function (t) { return t.link >= 0; }); })
      ? 'frames: link (solid) and filtered reference (faint); sphere: raw set-point<br>' : '') +
    (runs.some(function (r) { return r.actuators.length; })
      ? 'arrows: thrust, the largest ' + peak.force.toPrecision(3) + ' N (<span style="color:' + hex(SATURATED_COLOUR) + '">saturated</span>' +
        (runs.some(function (r) { return r.actuators.some(function (a) { return a.type === 'torque'; }); })
          ? ', <span style="color:' + hex(TORQUE_COLOUR) + '">torque source</span>' : '') + ')<br>' : '') +
    (runs.some(function (r) { return r.links.some(function (l) { return !l.in_fluid; }); })
      ? 'light, edged links: out of the fluid<br>' : '') +
    'line: base link path' + (runs.some(function (r) { return r.liquid; }) ? '; plane: the water surface' : '');
  // The text that stays (runs, status, notes) is written once; what changes with the time (the
  // task errors, the clock) is a text node each, rewritten only when its text changed, so that
  // the browser lays out and rasterises again only that line of its panel.
  var hudHtml = '';
  runs.forEach(function (r) {
    hudHtml += '<div class="run"><span class="swatch" style="background:' + hex(r.colour) + '"></span>' +
               esc(r.name) + '</div><div>' + esc(r.robot || '') + (r.controller ? ', ' + esc(r.controller) : ', open loop') +
               '; ' + statusLine(r) + '</div>';
    r.tasks.forEach(function (task) {
      hudHtml += '<div class="task">' + esc(task.name) + ' error: <span class="value"></span></div>';
    });
    r.notes.forEach(function (n) { hudHtml += '<div class="note">' + esc(n) + '</div>'; });
  });
  hudEl.innerHTML = hudHtml;
  var errorText = Array.prototype.map.call(hudEl.querySelectorAll('.value'), function (el) {
    return el.appendChild(document.createTextNode(''));
  });
  var clockText = clockEl.appendChild(document.createTextNode(''));
  function setText(node, text) { if (node.nodeValue !== text) node.nodeValue = text; }
  function hud() {
    var i = 0;
    runs.forEach(function (r) {
      r.tasks.forEach(function (task) {
        var m = task.components.length, cells = [];
        for (var c = 0; c < m; ++c) {
          cells.push(task.components[c] + ' ' + fmt(sample(task.error, m, r.at, c), task.units[c]));
        }
        setText(errorText[i++], cells.join(', '));
      });
    });
    setText(clockText, 't = ' + now.toFixed(2) + ' s / ' + tEnd.toFixed(2) + ' s');
    var ended = runs.filter(function (r) { return now >= r.t[r.t.length - 1] && r.status !== 'completed'; });
    var display = ended.length ? 'block' : 'none';
    if (endedEl.style.display !== display) endedEl.style.display = display;
    setHtml(endedEl, ended.map(function (r) {
      return esc(r.name) + ' ended here: ' + esc(r.status) + (r.message ? ' (' + esc(r.message) + ')' : '');
    }).join('<br>'));
  }
  function setHtml(el, html) {  // only a change touches the document
    if (el.aiauvHtml !== html) { el.aiauvHtml = html; el.innerHTML = html; }
  }

  // ---- controls and playback ----------------------------------------------------------------
  var slider = document.getElementById('slider'), playButton = document.getElementById('play');
  var speed = document.getElementById('speed'), follow = document.getElementById('follow');
  sliderPixels = slider.clientWidth;
  var playing = false, last = null;
  function setTime(t, fromSlider) {
    now = Math.max(tStart, Math.min(tEnd, t));
    sliderMoved = !!fromSlider;
    redraw();
    sliderMoved = false;
  }
  function redraw() {
    if (profile && bench && bench.from !== null && last >= bench.from) {
      profiledRedraw();
    } else {
      update();
      text();
      waterPass();
      renderer.render(world, camera);
    }
    if (params.probe !== undefined) probe({});
  }
  // The profile mode: the same frame, each part timed apart. The text part includes the
  // browser's style and layout of what changed (forced here, otherwise done after the frame's
  // script); each drawn part is drawn alone (its layer) and waited for (a one-pixel readPixels:
  // Chromium's gl.finish only flushes), so that its time includes the WebGL implementation's
  // work for it. Drawing in parts costs a little
  // more than drawing at once (a scene traversal and a wait per part): the wait part (a wait with
  // nothing to wait for) and the clear part (the background, nothing drawn) show how much.
  var profile = params.profile !== undefined ? {} : null, pixel = new Uint8Array(4);
  function finish(gl) { gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); }
  function profiledRedraw() {
    var gl = renderer.getContext(), times = {}, t0, t1;
    finish(gl);  // the previous frame's drawing is not this frame's
    t0 = performance.now();
    finish(gl);  // nothing to wait for: what a wait itself costs, in each drawn part below
    t1 = performance.now(); times.wait = t1 - t0; t0 = t1;
    update();
    t1 = performance.now(); times.script = t1 - t0; t0 = t1;
    text();
    void document.body.offsetHeight;
    t1 = performance.now(); times.text = t1 - t0; t0 = t1;
    waterPass();
    finish(gl);
    t1 = performance.now(); times.water_pass = t1 - t0; t0 = t1;
    camera.layers.set(31);  // nothing: the clear only
    renderer.render(world, camera);
    finish(gl);
    t1 = performance.now(); times.clear = t1 - t0; t0 = t1;
    var background = world.background;
    world.background = null;
    renderer.autoClear = false;
    PARTS.forEach(function (part, i) {
      if (!(shownLayers & (1 << (1 + i)))) return;
      camera.layers.set(1 + i);
      renderer.render(world, camera);
      finish(gl);
      t1 = performance.now(); times[part] = t1 - t0; t0 = t1;
    });
    world.background = background;
    renderer.autoClear = true;
    camera.layers.mask = shownLayers;
    for (var part in times) (profile[part] = profile[part] || []).push(times[part]);
  }
  slider.addEventListener('input', function () {
    setTime(tStart + Number(slider.value) / 100000 * (tEnd - tStart), true);
  });
  function setPlaying(p) {
    playing = p; last = null;
    playButton.textContent = p ? 'pause' : 'play';
    if (!p) text();  // the text and the slider of the frame it stopped at
    if (p && now >= tEnd) setTime(tStart);
    if (p) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', function () { setPlaying(!playing); });
  speed.addEventListener('change', function () { last = null; });
  ['trail', 'thrust', 'ghosts'].forEach(function (id) {
    document.getElementById(id).addEventListener('change', function (e) { show[id] = e.target.checked; redraw(); });
  });
  follow.addEventListener('change', redraw);
  document.getElementById('reset').addEventListener('click', function () { follow.checked = false; home(); redraw(); });
  window.addEventListener('keydown', function (e) {
    if (e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); }
    var r0 = runs[0];
    if (e.key === 'ArrowRight') setTime(r0.t[Math.min(frameAt(r0, now).k + 1, r0.t.length - 1)]);
    if (e.key === 'ArrowLeft') setTime(r0.t[Math.max(frameAt(r0, now + 1e-9).k - 1, 0)]);
  });
  window.addEventListener('resize', function () {
    camera.aspect = viewWidth() / viewHeight();
    renderer.setSize(viewWidth(), viewHeight());
    sliderPixels = slider.clientWidth;
    redraw();
  });

  var bench = null;
  function tick(ts) {
    if (!playing) return;
    if (last !== null) {
      var t = now + (ts - last) / 1000 * Number(speed.value);
      if (t >= tEnd) { t = bench ? tStart + (t - tEnd) : tEnd; }
      setTime(t);
      if (bench && ts >= bench.from) bench.frames.push(ts - last);
      if (!bench && now >= tEnd) { setPlaying(false); return; }
    }
    last = ts;
    if (bench && bench.from === null) bench.from = ts + bench.warmup_ms;
    if (bench && bench.frames.length && ts - bench.from >= bench.duration_ms) { finishBench(); return; }
    requestAnimationFrame(tick);
  }
  function stats(values) {
    var f = values.slice().sort(function (a, b) { return a - b; });
    var mean = values.reduce(function (s, x) { return s + x; }, 0) / f.length;
    return { frames: f.length, mean_ms: mean, median_ms: f[Math.floor(f.length / 2)],
             p95_ms: f[Math.floor(f.length * 0.95)], max_ms: f[f.length - 1] };
  }
  function finishBench() {
    setPlaying(false);
    var result = stats(bench.frames);
    result.fps = 1000 / result.mean_ms;
    result.warmup_ms = bench.warmup_ms;
    if (profile) {  // per part: the median and the mean ms per frame
      result.parts = {};
      for (var part in profile) {
        var s = stats(profile[part]);
        result.parts[part] = { median_ms: s.median_ms, mean_ms: s.mean_ms };
      }
    }
    probe({ bench: result });
  }

  // ---- test hooks -----------------------------------------------------------------------------
  function probe(extra) {
    var out = { ready: true, time: now, t_start: tStart, t_end: tEnd,
                width: renderer.domElement.width, height: renderer.domElement.height,
                view: camera.matrixWorldInverse.elements.slice(),
                projection: camera.projectionMatrix.elements.slice(),
                colours: runs.map(function (r) { return hex(r.colour); }),
                frames: runs.map(function (r) { return r.at.k; }),
                errors: window.aiauvErrors.slice(),
                antialias: renderer.getContextAttributes().antialias, software_gl: softwareGL,
                water_cover: waterCover, draw_calls: renderer.info.render.calls,
                revision: THREE.REVISION };
    for (var k in extra) out[k] = extra[k];
    var el = document.getElementById('aiauv-probe');
    if (!el) { el = document.createElement('pre'); el.id = 'aiauv-probe'; el.style.display = 'none'; document.body.appendChild(el); }
    el.textContent = JSON.stringify(out);
    document.title = 'probe ready';
  }
  window.aiauvReplay = {
    setTime: setTime, probe: probe, runs: runs,
    // bench: the intervals measured so far, or -1 during the warm-up (bench/replay_fps.py
    // measures the browser's CPU time over the same frames)
    benchFrames: function () { return bench && bench.from !== null && last >= bench.from ? bench.frames.length : -1; }
  };

  // hide=PART,PART (measurements: a frame without those parts) leaves drawn parts out.
  (params.hide || '').split(',').forEach(function (part) {
    if (PARTS.indexOf(part) >= 0) camera.layers.disable(1 + PARTS.indexOf(part));
  });
  shownLayers = camera.layers.mask;
  if (params.hud === '0') {  // a clean picture: only the clock
    ['hud', 'legend', 'controls'].forEach(function (id) { document.getElementById(id).style.display = 'none'; });
  }
  if (params.zoom) orbit.distance /= Math.max(Number(params.zoom) || 1, 1e-3);
  if (params.speed) speed.value = params.speed;
  if (params.follow !== undefined) follow.checked = true;
  setTime(params.t !== undefined ? Number(params.t) : tStart);
  if (params.bench !== undefined) {
    // The first two seconds are not measured: after loading, the browser compiles what the
    // first frames draw (with SwiftShader a stall of 0.2 to 1.5 s, depending on the load).
    bench = { duration_ms: 1000 * (Number(params.bench) || 3), warmup_ms: 2000, frames: [], from: null };
    setPlaying(true);
  } else if (params.play !== undefined) {
    setPlaying(true);
  }
})();
