// The page of `toposig view`: the mesh, its geodesic fields, persistence
// diagrams and signatures, from the data that the tool embedded in the page.
// The geodesic field of a vertex and its diagram are computed here, with the
// tool's edge lengths, by the tool's definitions (SPEC sections 1 and 2), so
// that they equal `toposig diagrams` to the last bit; the signatures are the
// tool's own values.
(function () {
  'use strict';

  // ---- the data --------------------------------------------------------------

  function decode(base64, Type) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return new Type(bytes.buffer);
  }

  function decodeShape(s) {
    return {
      name: s.name,
      vertexCount: s.vertices,
      positions: decode(s.positions, Float32Array),
      triangles: decode(s.triangles, Uint32Array)
    };
  }

  const data = JSON.parse(document.getElementById('toposig-data').textContent);
  const shape = decodeShape(data.mesh);
  const n = shape.vertexCount;
  const D = data.signature.dimension;
  const signatures = decode(data.signature.values, Float64Array);
  const labels = data.labels ? decode(data.labels, Int32Array) : null;
  const target = data.target ? decodeShape(data.target) : null;
  const image = data.target ? decode(data.target.map, Uint32Array) : null;
  const embeddedDiagrams = data.diagrams
    ? {offsets: decode(data.diagrams.offsets, Uint32Array), points: decode(data.diagrams.points, Float64Array)}
    : null;

  // ---- the geodesic field: Dijkstra on the edges, lengths from the tool --------

  function compressedGraph(vertexCount, edges, lengths) {
    const offsets = new Uint32Array(vertexCount + 1);
    for (let e = 0; e < edges.length; ++e) ++offsets[edges[e] + 1];
    for (let v = 0; v < vertexCount; ++v) offsets[v + 1] += offsets[v];
    const fill = offsets.slice(0, vertexCount);
    const neighbours = new Uint32Array(edges.length), weights = new Float64Array(edges.length);
    for (let e = 0; e < lengths.length; ++e) {
      const a = edges[2 * e], b = edges[2 * e + 1];
      neighbours[fill[a]] = b; weights[fill[a]++] = lengths[e];
      neighbours[fill[b]] = a; weights[fill[b]++] = lengths[e];
    }
    return {offsets: offsets, neighbours: neighbours, weights: weights};
  }

  const graph = compressedGraph(n, decode(data.mesh.edges, Uint32Array), decode(data.mesh.edge_lengths, Float64Array));

  // A binary heap of (key, vertex) with stale entries skipped when popped: the
  // floating-point distances do not depend on the order of the relaxations,
  // each being the least of d(u) + w(u, v) over the neighbours settled first.
  // Returns the distances and the reachable vertices in the order settled
  // (by nondecreasing distance).
  function geodesicField(source) {
    const distance = new Float64Array(n).fill(Infinity);
    const settled = new Uint8Array(n), order = new Uint32Array(n);
    let reached = 0;
    let keys = new Float64Array(64), items = new Uint32Array(64), size = 0;
    function push(key, item) {
      if (size === keys.length) {
        const k = new Float64Array(2 * size), it = new Uint32Array(2 * size);
        k.set(keys); it.set(items); keys = k; items = it;
      }
      let i = size++;
      while (i > 0) {
        const parent = (i - 1) >> 1;
        if (keys[parent] <= key) break;
        keys[i] = keys[parent]; items[i] = items[parent]; i = parent;
      }
      keys[i] = key; items[i] = item;
    }
    function pop() {
      const top = items[0], key = keys[--size], item = items[size];
      let i = 0;
      for (;;) {
        let child = 2 * i + 1;
        if (child >= size) break;
        if (child + 1 < size && keys[child + 1] < keys[child]) ++child;
        if (keys[child] >= key) break;
        keys[i] = keys[child]; items[i] = items[child]; i = child;
      }
      keys[i] = key; items[i] = item;
      return top;
    }
    distance[source] = 0;
    push(0, source);
    while (size > 0) {
      const u = pop();
      if (settled[u]) continue;
      settled[u] = 1;
      order[reached++] = u;
      const du = distance[u];
      for (let k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k) {
        const v = graph.neighbours[k], candidate = du + graph.weights[k];
        if (candidate < distance[v]) { distance[v] = candidate; push(candidate, v); }
      }
    }
    return {distance: distance, order: order.subarray(0, reached)};
  }

  // ---- the diagram: 0-dimensional persistence of the superlevel sets ----------

  // The root of v's set in a union-find forest, halving the path on the way.
  function findRoot(parent, v) {
    while (parent[v] !== v) { parent[v] = parent[parent[v]]; v = parent[v]; }
    return v;
  }

  // The reachable vertices by decreasing value, ties by smaller index first; a
  // vertex joins the components of its earlier neighbours into the one with
  // the earliest peak (the elder rule), and each other one dies there as the
  // point (value of the saddle, value of its peak). Points on the diagonal are
  // dropped; the component that never dies gives (max f, +inf).
  function superlevelDiagram(field) {
    const f = field.distance;
    // Dijkstra's order reversed is by decreasing value; runs of equal values
    // are then put by increasing index.
    const order = Array.from(field.order).reverse();
    for (let i = 0; i < order.length;) {
      let j = i + 1;
      while (j < order.length && f[order[j]] === f[order[i]]) ++j;
      if (j - i > 1) {
        const run = order.slice(i, j).sort(function (a, b) { return a - b; });
        for (let k = i; k < j; ++k) order[k] = run[k - i];
      }
      i = j;
    }
    const rank = new Int32Array(n).fill(-1);
    for (let i = 0; i < order.length; ++i) rank[order[i]] = i;
    const parent = new Int32Array(n), peak = new Int32Array(n);
    const points = [];
    const roots = [];
    for (let i = 0; i < order.length; ++i) {
      const v = order[i];
      roots.length = 0;
      for (let k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
        const u = graph.neighbours[k];
        if (rank[u] < 0 || rank[u] >= i) continue;
        const r = findRoot(parent, u);
        if (roots.indexOf(r) < 0) roots.push(r);
      }
      if (roots.length === 0) { parent[v] = v; peak[v] = v; continue; }
      let elder = roots[0];
      for (const r of roots) if (rank[peak[r]] < rank[peak[elder]]) elder = r;
      for (const r of roots) {
        if (r === elder) continue;
        if (f[v] !== f[peak[r]]) points.push([f[v], f[peak[r]]]);
        parent[r] = elder;
      }
      parent[v] = elder;
    }
    if (order.length > 0) points.push([f[order[0]], Infinity]);
    return points;
  }

  function embeddedDiagram(v) {
    const points = [];
    for (let k = embeddedDiagrams.offsets[v]; k < embeddedDiagrams.offsets[v + 1]; ++k)
      points.push([embeddedDiagrams.points[2 * k], embeddedDiagrams.points[2 * k + 1]]);
    return points;
  }

  function signatureOf(v) { return signatures.subarray(v * D, (v + 1) * D); }

  // ---- colours ------------------------------------------------------------------

  const viridisStops = [
    [0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
    [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
    [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];

  function viridis(t) {
    t = Math.min(1, Math.max(0, t)) * (viridisStops.length - 1);
    const i = Math.min(viridisStops.length - 2, Math.floor(t)), s = t - i;
    const a = viridisStops[i], b = viridisStops[i + 1];
    return [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])];
  }

  function cssColour(c) {
    return 'rgb(' + c.map(function (x) { return Math.round(255 * x); }).join(',') + ')';
  }

  // Well-separated hues for labels, by the golden angle.
  function labelColour(label) {
    const h = (label * 137.508) % 360 / 60, x = 1 - Math.abs(h % 2 - 1), c = 0.75, m = 0.2;
    const rgb = h < 1 ? [c, x * c, 0] : h < 2 ? [x * c, c, 0] : h < 3 ? [0, c, x * c]
      : h < 4 ? [0, x * c, c] : h < 5 ? [x * c, 0, c] : [c, 0, x * c];
    return [rgb[0] + m, rgb[1] + m, rgb[2] + m];
  }

  function positionColours(s) {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let v = 0; v < s.vertexCount; ++v)
      for (let c = 0; c < 3; ++c) {
        lo[c] = Math.min(lo[c], s.positions[3 * v + c]); hi[c] = Math.max(hi[c], s.positions[3 * v + c]);
      }
    const colours = new Float32Array(3 * s.vertexCount);
    for (let v = 0; v < s.vertexCount; ++v)
      for (let c = 0; c < 3; ++c)
        colours[3 * v + c] = hi[c] > lo[c] ? 0.15 + 0.85 * (s.positions[3 * v + c] - lo[c]) / (hi[c] - lo[c]) : 0.5;
    return colours;
  }

  const sourcePositionColours = target ? positionColours(shape) : null;
  // Each target vertex takes the mean colour of its preimages; grey for none.
  const targetColours = target ? (function () {
    const sum = new Float32Array(3 * target.vertexCount), count = new Uint32Array(target.vertexCount);
    for (let v = 0; v < n; ++v) {
      const t = image[v];
      ++count[t];
      for (let c = 0; c < 3; ++c) sum[3 * t + c] += sourcePositionColours[3 * v + c];
    }
    for (let t = 0; t < target.vertexCount; ++t)
      for (let c = 0; c < 3; ++c) sum[3 * t + c] = count[t] > 0 ? sum[3 * t + c] / count[t] : 0.55;
    return sum;
  })() : null;

  // ---- the state ------------------------------------------------------------------

  const state = {
    first: null,   // {vertex, field, diagram}
    second: null,
    colourBy: target ? 'position' : 'signature:0',
    radius: null,  // the ball's radius around the first selection, or null
    lastSelectionMs: 0,
    lastClick: null
  };

  function selection(v) {
    const field = geodesicField(v);
    return {vertex: v, field: field.distance,
      diagram: embeddedDiagrams ? embeddedDiagram(v) : superlevelDiagram(field)};
  }

  // ---- the 3D views -----------------------------------------------------------------

  function webglAvailable() {
    try {
      const canvas = document.createElement('canvas');
      const context = canvas.getContext('webgl') || canvas.getContext('experimental-webgl');
      return !!(window.WebGLRenderingContext && context);
    } catch (e) {
      return false;
    }
  }

  // Smooth normals: the area-weighted normals of the faces around each vertex.
  function vertexNormals(s) {
    const normals = new Float32Array(3 * s.vertexCount), p = s.positions, t = s.triangles;
    for (let f = 0; f < t.length; f += 3) {
      const a = 3 * t[f], b = 3 * t[f + 1], c = 3 * t[f + 2];
      const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
      for (const q of [a, b, c]) { normals[q] += nx; normals[q + 1] += ny; normals[q + 2] += nz; }
    }
    return normals;
  }

  // One view of a shape: a canvas with its own renderer, camera and controls. The
  // geometry is not indexed, so that a face can have a colour of its own.
  function View(container, s) {
    this.shape = s;
    const corners = s.triangles.length;
    const position = new Float32Array(3 * corners), normal = new Float32Array(3 * corners);
    const normals = vertexNormals(s);
    for (let k = 0; k < corners; ++k)
      for (let c = 0; c < 3; ++c) {
        position[3 * k + c] = s.positions[3 * s.triangles[k] + c];
        normal[3 * k + c] = normals[3 * s.triangles[k] + c];
      }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(position, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * corners), 3));
    geometry.computeBoundingSphere();
    this.geometry = geometry;
    this.renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xffffff);
    container.appendChild(this.renderer.domElement);
    this.container = container;
    this.scene = new THREE.Scene();
    const material = new THREE.MeshLambertMaterial({vertexColors: THREE.VertexColors, side: THREE.DoubleSide});
    this.mesh = new THREE.Mesh(geometry, material);
    this.scene.add(this.mesh);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.35));
    const sphere = geometry.boundingSphere;
    this.camera = new THREE.PerspectiveCamera(35, 1, sphere.radius / 100, sphere.radius * 100);
    const light = new THREE.DirectionalLight(0xffffff, 0.7);
    light.position.set(0.3, 0.5, 1);
    this.camera.add(light); // a headlight: the side facing the viewer is lit
    this.scene.add(this.camera);
    this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(sphere.center);
    this.markers = [];
    const self = this;
    this.controls.addEventListener('change', function () { self.render(); });
    this.resize();
    this.fit();
    // The canvas follows its container (a window resized, a panel shown).
    if (window.ResizeObserver) new ResizeObserver(function () { self.resize(); }).observe(container);
  }

  // The camera far enough on the z axis for the bounding sphere to fit the
  // narrower of the two fields of view.
  View.prototype.fit = function () {
    const sphere = this.geometry.boundingSphere, half = this.camera.fov / 2 * Math.PI / 180;
    const horizontal = Math.atan(Math.tan(half) * this.camera.aspect);
    const distance = 1.05 * sphere.radius / Math.sin(Math.min(half, horizontal));
    this.camera.position.set(sphere.center.x, sphere.center.y, sphere.center.z + distance);
    this.controls.update();
    this.render();
  };

  View.prototype.resize = function () {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  };

  View.prototype.render = function () { this.renderer.render(this.scene, this.camera); };

  View.prototype.setCornerColours = function (corners) {
    const attribute = this.geometry.attributes.color;
    attribute.array.set(corners);
    attribute.needsUpdate = true;
  };

  View.prototype.setVertexColours = function (colours) {
    const t = this.shape.triangles, corners = new Float32Array(3 * t.length);
    for (let k = 0; k < t.length; ++k) corners.set(colours.subarray(3 * t[k], 3 * t[k] + 3), 3 * k);
    this.setCornerColours(corners);
  };

  View.prototype.setMarkers = function (vertices) {
    for (const m of this.markers) this.scene.remove(m);
    this.markers = [];
    if (!this.markerGeometry)
      this.markerGeometry = new THREE.SphereBufferGeometry(this.geometry.boundingSphere.radius / 60, 16, 12);
    const colours = [0xe0301e, 0x1e6be0];
    for (let i = 0; i < vertices.length; ++i) {
      if (vertices[i] === null) continue;
      const marker = new THREE.Mesh(this.markerGeometry, new THREE.MeshBasicMaterial({color: colours[i]}));
      const p = this.shape.positions, v = vertices[i];
      marker.position.set(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
      this.scene.add(marker);
      this.markers.push(marker);
    }
  };

  // The vertex nearest to where the ray through a pixel first meets the surface.
  View.prototype.pick = function (clientX, clientY) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(2 * (clientX - rect.left) / rect.width - 1,
      1 - 2 * (clientY - rect.top) / rect.height);
    const raycaster = new THREE.Raycaster();
    raycaster.setFromCamera(ndc, this.camera);
    const hits = raycaster.intersectObject(this.mesh);
    if (hits.length === 0) return null;
    const hit = hits[0], t = this.shape.triangles, p = this.shape.positions;
    let best = null, bestDistance = Infinity;
    for (let c = 0; c < 3; ++c) {
      const v = t[3 * hit.faceIndex + c];
      const d = hit.point.distanceToSquared(new THREE.Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]));
      if (d < bestDistance) { bestDistance = d; best = v; }
    }
    return best;
  };

  // Where a vertex is drawn, in the page's client coordinates.
  View.prototype.project = function (v) {
    const p = this.shape.positions;
    const q = new THREE.Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return {x: rect.left + (q.x + 1) / 2 * rect.width, y: rect.top + (1 - q.y) / 2 * rect.height, depth: q.z,
      canvas: {left: rect.left, right: rect.right, top: rect.top, bottom: rect.bottom}};
  };

  // The time from a click's event to its selection shown, and to the next
  // frame painted (for the benchmark).
  function clickTimes(eventTime) {
    state.lastClick = {shownMs: performance.now() - eventTime, paintedMs: null};
    const click = state.lastClick;
    requestAnimationFrame(function () {
      setTimeout(function () { click.paintedMs = performance.now() - eventTime; });
    });
  }

  // Calls `onPick(vertex, shiftKey)` on a click that is not the end of a drag.
  View.prototype.onClick = function (onPick) {
    const canvas = this.renderer.domElement, self = this;
    let down = null;
    canvas.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', function (e) {
      if (!down || Math.abs(e.clientX - down[0]) + Math.abs(e.clientY - down[1]) > 4) return;
      down = null;
      const v = self.pick(e.clientX, e.clientY);
      if (v !== null) onPick(v, e.shiftKey);
      clickTimes(e.timeStamp);
    });
  };

  // ---- the panels ----------------------------------------------------------------------

  const SVG = 'http://www.w3.org/2000/svg';

  function svgElement(name, attributes, parent) {
    const e = document.createElementNS(SVG, name);
    for (const key in attributes) e.setAttribute(key, attributes[key]);
    if (parent) parent.appendChild(e);
    return e;
  }

  function svgText(parent, x, y, className, anchor, text) {
    svgElement('text', {x: x, y: y, 'class': className, 'text-anchor': anchor}, parent).textContent = text;
  }

  function digits(x) { return x === Infinity ? 'inf' : x.toPrecision(17); }

  function short(x) { return x === Infinity ? '\u221e' : Number(x.toPrecision(4)).toString(); }

  // Birth on x, death on y, the diagonal, the essential point on a dashed line
  // above the finite ones (GUDHI's convention); colour by persistence.
  function drawDiagram(container, diagram, caption) {
    container.textContent = '';
    const size = 290, margin = 54, inner = size - margin - 16;
    const svg = svgElement('svg', {width: size, height: size, viewBox: '0 0 ' + size + ' ' + size,
      'class': 'diagram-plot', role: 'img'}, container);
    svgElement('title', {}, svg).textContent = caption;
    let top = 0, largest = 0;
    for (const p of diagram) {
      top = Math.max(top, p[0], p[1] === Infinity ? p[0] : p[1]);
      if (p[1] !== Infinity) largest = Math.max(largest, p[1] - p[0]);
    }
    if (!(top > 0)) top = 1;
    const infinityY = margin - 16;
    const x = function (t) { return margin + inner * t / top; };
    const y = function (t) { return t === Infinity ? infinityY : margin + inner * (1 - t / top); };
    svgElement('rect', {x: margin, y: margin, width: inner, height: inner, 'class': 'frame'}, svg);
    svgElement('line', {x1: x(0), y1: y(0), x2: x(top), y2: y(top), 'class': 'diagonal'}, svg);
    svgElement('line', {x1: margin, y1: infinityY, x2: margin + inner, y2: infinityY, 'class': 'infinity'}, svg);
    svgText(svg, margin - 6, infinityY + 4, 'tick', 'end', '\u221e');
    for (const t of [0, top / 2, top]) {
      svgText(svg, x(t), margin + inner + 14, 'tick', 'middle', short(t));
      svgText(svg, margin - 4, y(t) + 4, 'tick', 'end', short(t));
    }
    svgText(svg, margin + inner / 2, margin + inner + 30, 'axis', 'middle', 'birth');
    svgElement('text', {x: 10, y: margin + inner / 2, 'class': 'axis', 'text-anchor': 'middle',
      transform: 'rotate(-90 10 ' + (margin + inner / 2) + ')'}, svg).textContent = 'death';
    for (const p of diagram) {
      const essential = p[1] === Infinity;
      const circle = svgElement('circle', {cx: x(p[0]), cy: y(p[1]), r: essential ? 5 : 4,
        fill: essential ? '#e0301e' : cssColour(viridis(largest > 0 ? (p[1] - p[0]) / largest : 1)),
        'class': essential ? 'point essential' : 'point',
        'data-birth': digits(p[0]), 'data-death': digits(p[1])}, svg);
      svgElement('title', {}, circle).textContent = '(' + digits(p[0]) + ', ' + digits(p[1]) + ')';
    }
  }

  function drawSignature(container, values, caption) {
    container.textContent = '';
    const width = 290, height = 150, margin = 24, left = 48, inner = height - 2 * margin;
    const svg = svgElement('svg', {width: width, height: height, viewBox: '0 0 ' + width + ' ' + height,
      'class': 'signature-plot', role: 'img'}, container);
    svgElement('title', {}, svg).textContent = caption;
    let top = 0;
    for (const v of values) top = Math.max(top, v);
    if (!(top > 0)) top = 1;
    const step = (width - left - margin) / values.length;
    svgElement('line', {x1: left, y1: height - margin, x2: width - margin, y2: height - margin, 'class': 'frame'}, svg);
    svgText(svg, left - 4, margin + 4, 'tick', 'end', short(top));
    svgText(svg, left - 4, height - margin, 'tick', 'end', '0');
    for (let i = 0; i < values.length; ++i) {
      const h = inner * Math.max(0, values[i]) / top;
      const bar = svgElement('rect', {x: left + i * step + 1, y: height - margin - h, width: Math.max(1, step - 2),
        height: h,
        'class': 'bar', 'data-index': i, 'data-value': digits(values[i])}, svg);
      svgElement('title', {}, bar).textContent = 's' + i + ' = ' + digits(values[i]);
      if (values.length <= 20)
        svgElement('text', {x: left + (i + 0.5) * step, y: height - margin + 12, 'class': 'tick',
          'text-anchor': 'middle'}, svg).textContent = 's' + i;
    }
  }

  function drawColourBar(lo, hi, title) {
    const bar = document.getElementById('colorbar');
    bar.textContent = '';
    if (lo === null) return;
    const svg = svgElement('svg', {width: 280, height: 40}, bar);
    const defs = svgElement('defs', {}, svg);
    const gradient = svgElement('linearGradient', {id: 'viridis-gradient'}, defs);
    for (let i = 0; i <= 10; ++i)
      svgElement('stop', {offset: (10 * i) + '%', 'stop-color': cssColour(viridis(i / 10))}, gradient);
    svgElement('rect', {x: 10, y: 4, width: 260, height: 14, fill: 'url(#viridis-gradient)'}, svg);
    svgText(svg, 10, 34, 'tick', 'start', short(lo));
    svgText(svg, 140, 34, 'tick', 'middle', title);
    svgText(svg, 270, 34, 'tick', 'end', short(hi));
  }

  // ---- putting it together -------------------------------------------------------------

  if (!target) document.getElementById('view-target').hidden = true;
  else document.getElementById('target-panel').hidden = false;
  const has3D = webglAvailable();
  let view = null, targetView = null;
  const viewport = document.getElementById('viewport');
  if (has3D) {
    try {
      const left = document.getElementById('view-source');
      view = new View(left, shape);
      if (target) {
        targetView = new View(document.getElementById('view-target'), target);
        targetView.setVertexColours(targetColours);
      }
    } catch (e) {
      view = null; targetView = null;
    }
  }
  if (!view) {
    viewport.classList.add('no-webgl');
    document.getElementById('no-webgl').hidden = false;
  }

  // The colour of each vertex (3 per vertex) for the current mode, with the
  // range of a colour bar, or face colours for the labels.
  function currentColours() {
    const mode = state.colourBy;
    if (mode === 'labels') {
      const colours = new Float32Array(3 * labels.length);
      for (let f = 0; f < labels.length; ++f) colours.set(labelColour(labels[f]), 3 * f);
      return {colours: colours, perFace: true, range: null};
    }
    if (mode === 'position') return {colours: sourcePositionColours, perFace: false, range: null};
    let value, title;
    if (mode === 'distance') {
      if (!state.first) return {colours: new Float32Array(3 * n).fill(0.7), perFace: false, range: null};
      value = state.first.field; title = 'distance from vertex ' + state.first.vertex;
    } else {
      const k = Number(mode.split(':')[1]);
      value = new Float64Array(n);
      for (let v = 0; v < n; ++v) value[v] = signatures[v * D + k];
      title = 'signature s' + k;
    }
    let lo = Infinity, hi = -Infinity;
    for (let v = 0; v < n; ++v) if (isFinite(value[v])) { lo = Math.min(lo, value[v]); hi = Math.max(hi, value[v]); }
    const colours = new Float32Array(3 * n);
    for (let v = 0; v < n; ++v)
      colours.set(isFinite(value[v]) ? viridis(hi > lo ? (value[v] - lo) / (hi - lo) : 0.5) : [0.6, 0.6, 0.6], 3 * v);
    return {colours: colours, perFace: false, range: [lo, hi], title: title};
  }

  // The ball of radius r around the first selection, tinted; and the
  // components of its complement, which the diagram counts: the points alive
  // at r (birth <= r < death, the essential one while r < its birth).
  function ballStatistics() {
    const f = state.first.field, r = state.radius;
    const parent = new Int32Array(n);
    let inside = 0, components = 0;
    for (let v = 0; v < n; ++v) parent[v] = v;
    for (let v = 0; v < n; ++v) {
      if (f[v] === Infinity) continue;
      if (f[v] <= r) { ++inside; continue; }
      ++components;
      for (let k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
        const u = graph.neighbours[k];
        if (f[u] === Infinity || f[u] <= r) continue;
        const a = findRoot(parent, u), b = findRoot(parent, v);
        if (a !== b) { parent[a] = b; --components; }
      }
    }
    return {inside: inside, components: components};
  }

  // The colour of each corner of the mesh: the mode's colour, tinted orange
  // inside the ball of the slider's radius.
  function updateColours() {
    const c = currentColours(), colours = c.colours, t = shape.triangles;
    const f = state.first ? state.first.field : null, r = state.radius;
    const orange = [1, 0.45, 0.1];
    const corners = new Float32Array(3 * t.length);
    for (let k = 0; k < t.length; ++k) {
      const from = 3 * (c.perFace ? Math.floor(k / 3) : t[k]);
      const inBall = f !== null && r !== null && f[t[k]] <= r;
      for (let j = 0; j < 3; ++j)
        corners[3 * k + j] = inBall ? 0.35 * colours[from + j] + 0.65 * orange[j] : colours[from + j];
    }
    if (view) view.setCornerColours(corners);
    drawColourBar(c.range ? c.range[0] : null, c.range ? c.range[1] : null, c.title || '');
    render();
  }

  function render() {
    if (view) view.render();
    if (targetView) targetView.render();
  }

  function showSelection() {
    const first = state.first, second = state.second;
    document.getElementById('selected-vertex').textContent = first ? String(first.vertex) : 'none';
    document.getElementById('second-vertex').textContent = second ? String(second.vertex) : 'none';
    document.getElementById('second-panel').hidden = !second;
    if (first) {
      drawDiagram(document.getElementById('diagram'), first.diagram, 'persistence diagram of vertex ' + first.vertex);
      drawSignature(document.getElementById('signature'), signatureOf(first.vertex),
        'signature of vertex ' + first.vertex);
      document.getElementById('eccentricity').textContent = short(first.diagram[first.diagram.length - 1][0]);
      document.getElementById('point-count').textContent = String(first.diagram.length);
    }
    if (second) {
      drawDiagram(document.getElementById('diagram-second'), second.diagram,
        'persistence diagram of vertex ' + second.vertex);
      drawSignature(document.getElementById('signature-second'), signatureOf(second.vertex),
        'signature of vertex ' + second.vertex);
      const x = signatureOf(first.vertex), y = signatureOf(second.vertex);
      let largest = 0;
      for (let i = 0; i < D; ++i) largest = Math.max(largest, Math.abs(x[i] - y[i]));
      const e = document.getElementById('signature-distance');
      e.textContent = short(largest);
      e.setAttribute('data-value', digits(largest));
    }
    if (target) {
      const t = document.getElementById('target-vertex');
      t.textContent = first ? String(image[first.vertex]) : 'none';
    }
    if (view) view.setMarkers([first ? first.vertex : null, second ? second.vertex : null]);
    if (targetView) targetView.setMarkers([first ? image[first.vertex] : null, second ? image[second.vertex] : null]);
    showBall();
  }

  function showBall() {
    const slider = document.getElementById('radius'), info = document.getElementById('ball-info');
    slider.disabled = !state.first;
    if (!state.first || state.radius === null) {
      info.textContent = 'move the slider to grow the geodesic ball';
      info.removeAttribute('data-radius'); info.removeAttribute('data-components');
      return;
    }
    const s = ballStatistics();
    document.getElementById('radius-value').textContent = short(state.radius);
    info.textContent = s.inside + ' vertices within ' + short(state.radius) + '; the rest of the surface in ' +
      s.components + (s.components === 1 ? ' piece' : ' pieces') +
      ', one per point of the diagram alive at this radius';
    info.setAttribute('data-radius', digits(state.radius));
    info.setAttribute('data-components', String(s.components));
    info.setAttribute('data-inside', String(s.inside));
  }

  function eccentricity() { return state.first.diagram[state.first.diagram.length - 1][0]; }

  // The colours change with the first selection only in these cases.
  function coloursFollowSelection() { return state.colourBy === 'distance' || state.radius !== null; }

  function select(v, second) {
    const start = performance.now();
    if (!(Number.isInteger(v) && v >= 0 && v < n)) throw new RangeError('no vertex ' + v + ' (0 to ' + (n - 1) + ')');
    let recolour = false;
    if (second && state.first) {
      state.second = state.second && state.second.vertex === v ? null : selection(v);
    } else {
      recolour = coloursFollowSelection() || !state.first;
      state.first = selection(v);
      state.second = null;
      state.radius = null;
      document.getElementById('radius').value = 0;
      if (!second) history.replaceState(null, '', '#vertex=' + v);
    }
    showSelection();
    if (recolour) updateColours();
    else render();
    state.lastSelectionMs = performance.now() - start;
    return state.lastSelectionMs;
  }

  function setRadius(r) {
    state.radius = r;
    history.replaceState(null, '', '#vertex=' + state.first.vertex + '&radius=' + r.toPrecision(6));
    const slider = document.getElementById('radius');
    slider.value = Math.round(1000 * Math.min(1, r / eccentricity()));
    showBall();
    updateColours();
  }

  // The controls.
  const colourSelect = document.getElementById('color-by');
  function addOption(value, text) {
    const o = document.createElement('option');
    o.value = value; o.textContent = text;
    colourSelect.appendChild(o);
  }
  if (target) addOption('position', 'position, through the map');
  for (let k = 0; k < D; ++k) addOption('signature:' + k, 'signature component s' + k);
  addOption('distance', 'geodesic distance from the selected vertex');
  if (labels) addOption('labels', 'face labels');
  colourSelect.value = state.colourBy;
  colourSelect.addEventListener('change', function () { state.colourBy = colourSelect.value; updateColours(); });

  document.getElementById('radius').addEventListener('input', function (e) {
    if (!state.first) return;
    setRadius(eccentricity() * Number(e.target.value) / 1000);
  });

  function vertexInput(id, second) {
    const input = document.getElementById(id);
    input.max = n - 1;
    input.addEventListener('change', function () {
      const v = Number(input.value);
      if (Number.isInteger(v) && v >= 0 && v < n) select(v, second);
    });
  }
  vertexInput('vertex-input', false);
  vertexInput('second-vertex-input', true);

  if (view)
    view.onClick(function (v, shift) { select(v, shift); });
  if (targetView)
    targetView.onClick(function (t, shift) {
      // A target vertex selects its first preimage, if it has one.
      for (let v = 0; v < n; ++v) if (image[v] === t) { select(v, shift); return; }
      document.getElementById('target-vertex').textContent = t + ' (no preimage)';
    });

  window.addEventListener('resize', function () { if (view) view.resize(); if (targetView) targetView.resize(); });

  // The fragment #vertex=I, optionally &radius=R: a link to a view.
  function fragment() {
    const vertex = /(?:^#|&)vertex=(\d+)/.exec(location.hash), radius = /&radius=([0-9.eE+-]+)/.exec(location.hash);
    const v = vertex ? Number(vertex[1]) : null;
    return {vertex: v !== null && v < n ? v : null,
      radius: radius && isFinite(Number(radius[1])) ? Number(radius[1]) : null};
  }
  function showFragment() {
    const f = fragment();
    if (f.vertex === null) return false;
    if (!state.first || state.first.vertex !== f.vertex) select(f.vertex, false);
    if (f.radius !== null && f.radius >= 0 && f.radius !== state.radius) setRadius(f.radius);
    return true;
  }
  window.addEventListener('hashchange', showFragment);

  document.getElementById('mesh-name').textContent = shape.name;
  document.getElementById('mesh-size').textContent = n + ' vertices, ' + shape.triangles.length / 3 + ' triangles';
  document.getElementById('settings').textContent = data.distance + ' distances, signatures of ' + D +
    ' components' + (data.signature.log_scaling ? ', log(1 + t) scaling' : ', no scaling') +
    (data.signature.eccentricity_term ? ', eccentricity first' : '') +
    (embeddedDiagrams ? ' (the diagrams are the tool\'s; the field and the ball are the edge-graph distance)' : '');

  if (!showFragment()) select(data.vertex, false);

  // What the tests and the curious read.
  window.toposigView = {
    vertexCount: n,
    targetVertexCount: target ? target.vertexCount : 0,
    hasWebGL: !!view,
    select: select,
    setRadius: setRadius,
    project: function (v, onTarget) { const w = onTarget ? targetView : view; return w ? w.project(v) : null; },
    selected: function () { return state.first ? state.first.vertex : null; },
    lastSelectionMs: function () { return state.lastSelectionMs; },
    lastClick: function () { return state.lastClick; },
    ready: true
  };
  document.body.setAttribute('data-ready', 'true');
})();
