// The replay page's script (framework/view/page/viewer.js), inlined with three.js r111 by
// embed_page.cmake. It reads the runs from the #foresight-data element (framework/view/
// page_data.hpp writes it) and draws them in 3D on one clock: agents with their flown paths,
// committed trajectories and candidates; obstacles with their true paths, boxes and forecasts
// (means and 1-sigma ellipsoids, one per hypothesis); optional layers; the run's metrics and
// collisions. window.foresightView exposes the scene as data for tests (tests/viewer).
(function () {
  'use strict';

  const timings = { scriptStart: performance.now() };  // ms since navigation, for docs/viewer.md
  readData().then((data) => {
    timings.parsed = performance.now();
    start(data);
  }).catch((error) => console.error('foresight view: the page cannot show its runs: ' + (error.stack || error)));

  /// The runs' data: JSON, compressed with zlib and written in base64 by foresight view
  /// (view_page.hpp), inflated here by the browser's own DecompressionStream.
  async function readData() {
    const text = document.getElementById('foresight-data').textContent.trim();
    const bytes = Uint8Array.fromBase64 ? Uint8Array.fromBase64(text) : decodeBase64(text);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return JSON.parse(await new Response(stream).text());
  }

  function decodeBase64(text) {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  function start(data) {
    const runs = data.runs;
    THREE.Object3D.DefaultUp.set(0, 0, 1);

    // ---------------------------------------------------------------------------------------------
    // Small helpers

    const AGENT_HUES = [0.58, 0.36, 0.75, 0.47, 0.66, 0.28, 0.52, 0.83];
    const OBSTACLE_COLOURS = ['#d62728', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#bcbd22',
      '#7f7f7f', '#c49c94', '#f7b6d2', '#dbdb8d'];
    const ACCEPTED = new THREE.Color('#2ca02c');
    const REFUSED = new THREE.Color('#d62728');
    const CONTACT = new THREE.Color('#ff0000');
    const CANDIDATE_WINDOW = 1.0;  // s: candidates decided this long before now are drawn
    const CANDIDATES_PER_AGENT = 4;

    function agentColour(index, count) {
      const hue = count <= AGENT_HUES.length ? AGENT_HUES[index] : (0.5 + 0.4 * index / count) % 1;
      return new THREE.Color().setHSL(hue, 0.75, 0.42);
    }

    function obstacleColour(index) {
      return new THREE.Color(OBSTACLE_COLOURS[index % OBSTACLE_COLOURS.length]);
    }

    function element(tag, attributes, text) {
      const node = document.createElement(tag);
      for (const [key, value] of Object.entries(attributes || {})) node.setAttribute(key, value);
      if (text !== undefined) node.textContent = text;
      return node;
    }

    function fixed(value, digits, unit) {
      if (value === null || value === undefined || !isFinite(value)) return '–';
      return value.toFixed(digits) + (unit || '');
    }

    /// The last index i with times[i] <= t (-1 before the first).
    function lastAtOrBefore(times, t) {
      let low = 0, high = times.length - 1, found = -1;
      while (low <= high) {
        const middle = (low + high) >> 1;
        if (times[middle] <= t + 1e-9) { found = middle; low = middle + 1; } else high = middle - 1;
      }
      return found;
    }

    /// The position at t on a truth path {t, p, v}: cubic Hermite between the samples (exact at
    /// them), the end samples held outside.
    function truthAt(truth, t, out) {
      const times = truth.t, p = truth.p, v = truth.v;
      const n = times.length;
      if (n === 0) return out.set(0, 0, 0);
      const i = lastAtOrBefore(times, t);
      if (i < 0) return out.set(p[0], p[1], p[2]);
      if (i >= n - 1 || times[i] === t) return out.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      const h = times[i + 1] - times[i];
      const s = (t - times[i]) / h;
      const s2 = s * s, s3 = s2 * s;
      const h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      const a = 3 * i, b = 3 * (i + 1);
      return out.set(
        h00 * p[a] + h10 * h * v[a] + h01 * p[b] + h11 * h * v[b],
        h00 * p[a + 1] + h10 * h * v[a + 1] + h01 * p[b + 1] + h11 * h * v[b + 1],
        h00 * p[a + 2] + h10 * h * v[a + 2] + h01 * p[b + 2] + h11 * h * v[b + 2]);
    }

    function lineGeometry(positions) {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(positions), 3));
      return geometry;
    }

    /// A line whose vertices change with the clock: room for `capacity` vertices, drawn up to the
    /// count set().
    /// LineSegments or a Mesh whose vertices change with the time (the hulls layer); grown as needed.
    function dynamicSegments(material) { return dynamicObject(new THREE.LineSegments(new THREE.BufferGeometry(), material)); }
    function dynamicMesh(material) { return dynamicObject(new THREE.Mesh(new THREE.BufferGeometry(), material)); }
    function dynamicObject(object) {
      object.frustumCulled = false;
      object.visible = false;
      return object;
    }
    function fillDynamic(object, values) {
      const geometry = object.geometry;
      let attribute = geometry.getAttribute('position');
      if (!attribute || attribute.array.length < values.length) {
        attribute = new THREE.BufferAttribute(new Float32Array(Math.max(values.length, 96)), 3);
        attribute.setUsage(THREE.DynamicDrawUsage);
        geometry.setAttribute('position', attribute);
      }
      attribute.array.set(values);
      attribute.needsUpdate = true;
      geometry.setDrawRange(0, values.length / 3);
      object.visible = values.length > 0;
    }

    function dynamicLine(capacity, material, segments) {
      const geometry = new THREE.BufferGeometry();
      const attribute = new THREE.BufferAttribute(new Float32Array(3 * Math.max(capacity, 2)), 3);
      attribute.setUsage(THREE.DynamicDrawUsage);
      geometry.setAttribute('position', attribute);
      geometry.setDrawRange(0, 0);
      const line = segments ? new THREE.LineSegments(geometry, material) : new THREE.Line(geometry, material);
      line.frustumCulled = false;
      line.visible = false;
      return line;
    }

    function finishDynamic(line, count) {
      line.geometry.setDrawRange(0, count);
      line.geometry.attributes.position.needsUpdate = true;
      line.geometry.computeBoundingSphere();
      line.visible = count > 1;
    }

    function marker(colour, size) {
      const geometry = lineGeometry([0, 0, 0]);
      return new THREE.Points(geometry, new THREE.PointsMaterial({ color: colour, size: size, sizeAttenuation: false }));
    }

    /// Geometries made once and shared by every object of that shape (a 32-agent run has hundreds).
    const sharedGeometries = new Map();
    function shared(key, make) {
      if (!sharedGeometries.has(key)) sharedGeometries.set(key, make());
      return sharedGeometries.get(key);
    }

    function wireBox(halfExtent, colour, opacity) {
      const edges = shared('edges ' + halfExtent.join(' '), () => new THREE.EdgesGeometry(
        new THREE.BoxBufferGeometry(2 * halfExtent[0], 2 * halfExtent[1], 2 * halfExtent[2])));
      return new THREE.LineSegments(edges,
        new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity: opacity }));
    }

    // ---------------------------------------------------------------------------------------------
    // Layers: what can be shown or hidden, and whether any run has it

    const anyRun = (test) => runs.some(test);
    const LAYERS = [
      { key: 'labels', name: 'names', on: true },
      { key: 'paths', name: 'flown paths', on: true },
      { key: 'committed', name: 'committed', on: true },
      { key: 'candidates', name: 'candidates', on: true },
      { key: 'obstacles', name: 'obstacles', on: true },
      { key: 'obstaclePaths', name: 'obstacle paths', on: true },
      { key: 'forecasts', name: 'forecasts', on: true },
      { key: 'ellipsoids', name: '1σ ellipsoids', on: true },
      { key: 'perception', name: 'perception', on: false,
        available: anyRun((r) => r.agents.some((a) => a.perception_range !== null)) },
      { key: 'staticBoxes', name: 'static boxes', on: true,
        available: anyRun((r) => r.layers.static_boxes.length > 0) },
      { key: 'hulls', name: 'hulls and planes', on: false,
        available: anyRun((r) => r.plans.some((p) => p.hulls !== undefined)),
        missing: 'nothing recorded: the run log has no hull rows (the planner\'s record_geometry is off)' },
      { key: 'bounds', name: anyRun((r) => r.layers.arenas.length > 0) ? 'arena' : 'world bounds', on: true },
      { key: 'grid', name: 'ground grid', on: true },
    ];
    const layerOn = {};
    for (const layer of LAYERS) layerOn[layer.key] = layer.on && layer.available !== false;

    // ---------------------------------------------------------------------------------------------
    // One run's objects

    class RunView {
      constructor(run, index) {
        this.run = run;
        this.index = index;
        this.group = new THREE.Group();
        this.layers = {};
        for (const layer of LAYERS) {
          this.layers[layer.key] = new THREE.Group();
          this.group.add(this.layers[layer.key]);
        }
        this.faded = false;  // the second run in one scene: lighter colours
        this.buildAgents();
        this.buildObstacles();
        this.buildForecasts();
        this.buildStatic();
        this.indexPlans();
      }

      buildAgents() {
        const run = this.run;
        this.agents = run.agents.map((agent, a) => {
          const colour = agentColour(a, run.agents.length);
          const view = { agent: agent, colour: colour, position: new THREE.Vector3() };
          const material = new THREE.MeshLambertMaterial({ color: colour });
          view.sphere = new THREE.Mesh(shared('sphere ' + agent.radius, () => new THREE.SphereBufferGeometry(agent.radius, 20, 14)), material);
          view.sphere.userData.tooltip = () => this.agentTooltip(a);
          view.marker = marker(colour, 7);
          this.group.add(view.sphere, view.marker);
          view.full = new THREE.Line(lineGeometry(agent.truth.p),
            new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.22 }));
          view.flownPositions = new Float32Array(agent.truth.p.length + 3);
          view.flownPositions.set(agent.truth.p);
          const flown = new THREE.BufferGeometry();
          flown.setAttribute('position', new THREE.BufferAttribute(view.flownPositions, 3));
          view.flown = new THREE.Line(flown, new THREE.LineBasicMaterial({ color: colour }));
          view.flown.frustumCulled = false;
          view.saved = null;  // the sample the moving end vertex overwrote: [index, x, y, z]
          const goal = marker(colour, 11);
          goal.position.fromArray(agent.goal);
          this.layers.paths.add(view.full, view.flown, goal);
          view.committed = dynamicLine(64, new THREE.LineBasicMaterial({ color: colour }));
          view.committed.userData.tooltip = () => view.committedTooltip;
          this.layers.committed.add(view.committed);
          view.candidates = [];
          for (let k = 0; k < CANDIDATES_PER_AGENT; ++k) {
            const line = dynamicLine(64, new THREE.LineBasicMaterial({ color: ACCEPTED, transparent: true, opacity: 0.8 }));
            line.userData.tooltip = () => line.userData.text;
            view.candidates.push(line);
            this.layers.candidates.add(line);
          }
          if (agent.perception_range !== null) {
            view.perception = new THREE.LineSegments(
              shared('wire sphere', () => new THREE.WireframeGeometry(new THREE.SphereBufferGeometry(1, 24, 12))),
              new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.12 }));
            view.perception.scale.setScalar(agent.perception_range);
            this.layers.perception.add(view.perception);
          }
          view.hullEdges = dynamicSegments(new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.7 }));
          view.planes = dynamicMesh(new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false }));
          view.geometryPlan = -1;  // the plan whose hulls and planes are drawn
          view.hullsShown = 0;
          view.planesShown = 0;
          this.layers.hulls.add(view.hullEdges, view.planes);
          view.label = element('div', { class: 'label' }, agent.name);
          view.label.style.color = '#' + colour.getHexString();
          return view;
        });
        this.contactsOf = run.agents.map((_, a) => run.contacts.filter((c) => c.agent === a ||
          (c.kind === 'agent' && c.other === a)));
      }

      buildObstacles() {
        this.obstacles = this.run.obstacles.map((obstacle, o) => {
          const colour = obstacleColour(o);
          const view = { obstacle: obstacle, colour: colour, position: new THREE.Vector3() };
          const h = obstacle.half_extent;
          view.box = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * h[0], 2 * h[1], 2 * h[2]),
            new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity: 0.85 }));
          view.box.userData.tooltip = () => `obstacle ${obstacle.id} at ${this.describe(view.position)}\n` +
            `box ${h.map((x) => (2 * x).toFixed(2)).join(' × ')} m`;
          view.edges = wireBox(h, colour, 1);
          view.marker = marker(colour, 6);
          // Without a simulated world an obstacle is known by its forecasts only: no box, no path.
          if (obstacle.truth.t.length) this.layers.obstacles.add(view.box, view.edges, view.marker);
          view.path = new THREE.Line(lineGeometry(obstacle.truth.p),
            new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.45 }));
          this.layers.obstaclePaths.add(view.path);
          return view;
        });
      }

      /// Forecasts by (agent, obstacle), each list in the order made; drawing pools per obstacle.
      buildForecasts() {
        const run = this.run;
        const nObstacles = run.obstacles.length;
        this.forecastLists = new Map();
        let points = 2, hypotheses = 1;
        const gaps = [];
        run.forecasts.forEach((f, i) => {
          const key = f.agent * nObstacles + f.obstacle;
          if (!this.forecastLists.has(key)) this.forecastLists.set(key, { t0: [], index: [] });
          const list = this.forecastLists.get(key);
          if (list.t0.length) gaps.push(f.t0 - list.t0[list.t0.length - 1]);
          list.t0.push(f.t0);
          list.index.push(i);
          hypotheses = Math.max(hypotheses, f.hypotheses.length);
          for (const h of f.hypotheses) points = Math.max(points, h.dt.length);
        });
        gaps.sort((x, y) => x - y);
        const gap = gaps.length ? gaps[gaps.length >> 1] : 0.1;
        this.forecastStale = Math.max(0.25, 2.5 * gap);  // s after which a forecast is not shown
        const slots = run.agents.length * hypotheses;
        const unit = new THREE.SphereBufferGeometry(1, 16, 10);
        this.forecastViews = this.obstacles.map((obstacle) => {
          const lines = dynamicLine(2 * slots * points, new THREE.LineBasicMaterial({
            color: obstacle.colour, transparent: true, opacity: 0.9 }), true);
          lines.userData.tooltip = () => lines.userData.text;
          const ellipsoids = new THREE.InstancedMesh(unit, new THREE.MeshLambertMaterial({
            color: obstacle.colour, transparent: true, opacity: 0.1, depthWrite: false }), slots * points);
          ellipsoids.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
          ellipsoids.frustumCulled = false;
          ellipsoids.count = 0;
          const boxes = [];
          for (let s = 0; s < run.agents.length; ++s) {
            const box = wireBox(obstacle.obstacle.half_extent, obstacle.colour, 0.7);
            box.visible = false;
            boxes.push(box);
            this.layers.forecasts.add(box);
          }
          this.layers.forecasts.add(lines);
          this.layers.ellipsoids.add(ellipsoids);
          return { lines: lines, ellipsoids: ellipsoids, boxes: boxes };
        });
      }

      buildStatic() {
        for (const box of this.run.layers.static_boxes) {
          const mesh = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * box.half_extent[0], 2 * box.half_extent[1],
            2 * box.half_extent[2]), new THREE.MeshLambertMaterial({ color: '#8a9099', transparent: true, opacity: 0.5 }));
          mesh.position.fromArray(box.center);
          const edges = wireBox(box.half_extent, '#5d6470', 1);
          edges.position.fromArray(box.center);
          mesh.userData.tooltip = () => 'static box ' + box.half_extent.map((x) => (2 * x).toFixed(2)).join(' × ') + ' m';
          this.layers.staticBoxes.add(mesh, edges);
        }
      }

      /// Plans by agent, and each agent's plans with a candidate in decision order.
      indexPlans() {
        this.plansOf = this.run.agents.map(() => []);
        this.candidatesOf = this.run.agents.map(() => ({ decided: [], index: [] }));
        this.committedOf = this.run.agents.map(() => ({ decided: [], index: [] }));
        this.run.plans.forEach((plan, i) => {
          this.plansOf[plan.agent].push(i);
          if (plan.decided === null || plan.st.length === 0) return;
          const lists = plan.committed ? [this.candidatesOf, this.committedOf] : [this.candidatesOf];
          for (const list of lists) {
            list[plan.agent].decided.push(plan.decided);
            list[plan.agent].index.push(i);
          }
        });
      }

      describe(v) {
        return `(${v.x.toFixed(2)}, ${v.y.toFixed(2)}, ${v.z.toFixed(2)}) m`;
      }

      agentTooltip(a) {
        const view = this.agents[a];
        const m = this.metricsOf(a);
        let text = `${view.agent.name} (${this.run.label}) at ${this.describe(view.position)}\n` +
          `${view.agent.predictor} / ${view.agent.planner}, radius ${view.agent.radius} m`;
        if (m) text += `\n${m.success ? 'succeeded' : 'failed'}; min clearance ${fixed(m.min_obstacle_clearance, 2, ' m')}`;
        return text;
      }

      metricsOf(a) {
        const agents = (this.run.summary && this.run.summary.agents) || [];
        return agents.find((m) => m.name === this.run.agents[a].name);
      }

      planText(plan) {
        const agent = this.run.agents[plan.agent].name;
        const decided = plan.decided === null ? '' : `, decided at ${plan.decided.toFixed(2)} s`;
        const outcome = plan.committed ? 'committed' : 'refused: ' + (plan.reason || 'kept the committed trajectory');
        return `${agent}: plan started at ${plan.t.toFixed(2)} s${decided}\n${plan.status}, ${outcome}`;
      }

      setFaded(faded) {
        this.faded = faded;
        const tint = (colour) => faded ? colour.clone().lerp(new THREE.Color('#ffffff'), 0.45) : colour;
        this.agents.forEach((view) => {
          for (const object of [view.sphere, view.marker, view.full, view.flown, view.committed]) {
            object.material.color.copy(tint(view.colour));
          }
          view.label.textContent = view.agent.name + (faded ? ' · ' + this.run.label : '');
        });
      }

      setTime(t, forecasters) {
        this.time = t;
        this.agents.forEach((view, a) => this.placeAgent(view, a, t));
        this.obstacles.forEach((view) => {
          if (!view.obstacle.truth.t.length) return;  // known by its forecasts only
          truthAt(view.obstacle.truth, t, view.position);
          view.box.position.copy(view.position);
          view.edges.position.copy(view.position);
          view.marker.position.copy(view.position);
        });
        this.agents.forEach((view, a) => {
          this.drawCommitted(view, a, t);
          this.drawCandidates(view, a, t);
          this.drawGeometry(view, a, t);
        });
        this.drawForecasts(t, forecasters);
      }

      placeAgent(view, a, t) {
        const truth = view.agent.truth;
        truthAt(truth, t, view.position);
        view.sphere.position.copy(view.position);
        view.marker.position.copy(view.position);
        if (view.perception) view.perception.position.copy(view.position);
        // The flown path: the samples up to t, then the agent where it is now.
        const positions = view.flownPositions;
        if (view.saved) positions.set(view.saved.slice(1), 3 * view.saved[0]);
        const i = lastAtOrBefore(truth.t, t);
        const end = i + 1;
        view.saved = [end, positions[3 * end], positions[3 * end + 1], positions[3 * end + 2]];
        positions[3 * end] = view.position.x;
        positions[3 * end + 1] = view.position.y;
        positions[3 * end + 2] = view.position.z;
        view.flown.geometry.setDrawRange(0, end + 1);
        view.flown.geometry.attributes.position.needsUpdate = true;
        const touching = this.contactsOf[a].some((c) => c.start - 1e-9 <= t && t <= c.end + this.run.logged_truth_step);
        const colour = touching ? CONTACT : (this.faded ? view.colour.clone().lerp(new THREE.Color('#ffffff'), 0.45) : view.colour);
        view.sphere.material.color.copy(colour);
        view.marker.material.color.copy(colour);
        view.marker.material.size = touching ? 12 : 7;
      }

      /// The trajectory the agent is committed to at t: the last committed candidate decided by t,
      /// from where the agent is now on.
      drawCommitted(view, a, t) {
        const list = this.committedOf[a];
        const k = lastAtOrBefore(list.decided, t);
        if (k < 0) { view.committed.visible = false; view.committedTooltip = ''; return; }
        const plan = this.run.plans[list.index[k]];
        this.fillLine(view.committed, plan, t, view.position);
        view.committedTooltip = 'committed trajectory of ' + this.planText(plan);
      }

      /// The planner's hulls (every edge between two vertices of a hull: all six of MINVO's and
      /// Bezier's tetrahedra) and separating planes (a square on each, centred where the plane is
      /// nearest its hull's centroid) of the committed plan at t, when the log recorded them.
      drawGeometry(view, a, t) {
        const list = this.committedOf[a];
        const k = lastAtOrBefore(list.decided, t);
        const index = k < 0 ? -1 : list.index[k];
        if (index === view.geometryPlan) return;
        view.geometryPlan = index;
        const plan = index < 0 ? null : this.run.plans[index];
        const hulls = (plan && plan.hulls) || [];
        const planes = (plan && plan.planes) || [];
        const edges = [];
        const radius = [];
        for (const hull of hulls) {
          const v = hull.v;
          const n = v.length / 3;
          for (let i = 0; i < n; ++i)
            for (let j = i + 1; j < n; ++j) edges.push(v[3 * i], v[3 * i + 1], v[3 * i + 2], v[3 * j], v[3 * j + 1], v[3 * j + 2]);
          let cx = 0, cy = 0, cz = 0;
          for (let i = 0; i < n; ++i) { cx += v[3 * i] / n; cy += v[3 * i + 1] / n; cz += v[3 * i + 2] / n; }
          let r = 0;
          for (let i = 0; i < n; ++i) r = Math.max(r, Math.hypot(v[3 * i] - cx, v[3 * i + 1] - cy, v[3 * i + 2] - cz));
          radius.push(r);
        }
        const triangles = [];
        const normal = new THREE.Vector3(), u = new THREE.Vector3(), w = new THREE.Vector3(), centre = new THREE.Vector3();
        for (const plane of planes) {
          normal.fromArray(plane.n).normalize();
          centre.fromArray(plane.p);
          u.set(1, 0, 0);
          if (Math.abs(normal.x) > 0.9) u.set(0, 1, 0);
          u.cross(normal).normalize();
          w.crossVectors(normal, u);
          const half = Math.max(0.15, plane.hull === null ? 0 : radius[plane.hull] || 0);
          const corner = (su, sw) => centre.clone().addScaledVector(u, su * half).addScaledVector(w, sw * half).toArray();
          const [c0, c1, c2, c3] = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
          triangles.push(...c0, ...c1, ...c2, ...c0, ...c2, ...c3);
        }
        fillDynamic(view.hullEdges, edges);
        fillDynamic(view.planes, triangles);
        view.hullsShown = hulls.length;
        view.planesShown = planes.length;
      }

      drawCandidates(view, a, t) {
        const list = this.candidatesOf[a];
        const last = lastAtOrBefore(list.decided, t);
        view.candidates.forEach((line, slot) => {
          const k = last - slot;
          const plan = k >= 0 ? this.run.plans[list.index[k]] : null;
          if (!plan || plan.decided < t - CANDIDATE_WINDOW) { line.visible = false; return; }
          this.fillLine(line, plan, -Infinity, null);
          line.material.color.copy(plan.committed ? ACCEPTED : REFUSED);
          line.material.opacity = 0.85 - 0.18 * slot;
          line.userData.text = 'candidate of ' + this.planText(plan);
        });
      }

      /// A plan's candidate samples from time `from` on, after the point `start` when given.
      fillLine(line, plan, from, start) {
        const attribute = line.geometry.attributes.position;
        let array = attribute.array;
        const needed = 3 * (plan.st.length + 1);
        if (array.length < needed) {
          array = new Float32Array(needed);
          line.geometry.setAttribute('position', new THREE.BufferAttribute(array, 3).setUsage(THREE.DynamicDrawUsage));
        }
        let n = 0;
        if (start) { array[0] = start.x; array[1] = start.y; array[2] = start.z; n = 1; }
        for (let i = 0; i < plan.st.length; ++i) {
          if (plan.st[i] < from) continue;
          array[3 * n] = plan.sp[3 * i];
          array[3 * n + 1] = plan.sp[3 * i + 1];
          array[3 * n + 2] = plan.sp[3 * i + 2];
          ++n;
        }
        finishDynamic(line, n);
      }

      /// For each obstacle, the latest forecast of each forecasting agent (made at most
      /// forecastStale s ago): its mean over the horizon, its 1-sigma ellipsoids, and the box where
      /// it says the obstacle is now.
      drawForecasts(t, forecasters) {
        const run = this.run;
        const matrix = new THREE.Matrix4(), rotation = new THREE.Quaternion();
        const scale = new THREE.Vector3(), centre = new THREE.Vector3();
        this.forecastsShown = 0;
        this.forecastViews.forEach((view, o) => {
          const positions = view.lines.geometry.attributes.position.array;
          let vertices = 0, instances = 0, boxes = 0;
          const texts = [];
          const horizon = state.horizon;
        for (const a of forecasters) {
            const list = this.forecastLists.get(a * run.obstacles.length + o);
            if (!list) continue;
            const k = lastAtOrBefore(list.t0, t);
            if (k < 0 || t - list.t0[k] > this.forecastStale) continue;
            const forecast = run.forecasts[list.index[k]];
            ++this.forecastsShown;
            texts.push(`${run.agents[a].name}'s forecast of obstacle ${run.obstacles[o].id}, made at ${forecast.t0.toFixed(2)} s`);
            for (const h of forecast.hypotheses) {
              const mean = h.mean;
              let n = 0;  // the points within the horizon shown
              while (n < h.dt.length && h.dt[n] <= horizon + 1e-9) ++n;
              if (forecast.hypotheses.length > 1) texts.push(`  hypothesis weight ${h.weight.toFixed(2)}`);
              for (let i = 0; i + 1 < n; ++i) {
                positions.set(mean.slice(3 * i, 3 * i + 6), 3 * vertices);
                vertices += 2;
              }
              for (let i = 0; i < n; ++i) {
                const e = h.ellipsoids;
                rotation.set(e[7 * i], e[7 * i + 1], e[7 * i + 2], e[7 * i + 3]);
                scale.set(Math.max(e[7 * i + 4], 1e-4), Math.max(e[7 * i + 5], 1e-4), Math.max(e[7 * i + 6], 1e-4));
                centre.set(mean[3 * i], mean[3 * i + 1], mean[3 * i + 2]);
                matrix.compose(centre, rotation, scale);
                view.ellipsoids.setMatrixAt(instances++, matrix);
              }
            }
            const box = view.boxes[boxes++];
            box.position.copy(forecastMeanAt(forecast.hypotheses[0], t - forecast.t0, centre));
            box.visible = true;
          }
          for (let b = boxes; b < view.boxes.length; ++b) view.boxes[b].visible = false;
          finishDynamic(view.lines, vertices);
          view.lines.userData.text = texts.join('\n');
          view.ellipsoids.count = instances;
          view.ellipsoids.instanceMatrix.needsUpdate = true;
        });
      }

      /// What the scene shows, as data for tests: positions in the scene's coordinates.
      snapshot() {
        const v = new THREE.Vector3();
        return {
          label: this.run.label,
          agents: this.agents.map((view) => ({ name: view.agent.name, position: view.sphere.getWorldPosition(v).toArray() })),
          obstacles: this.obstacles.map((view) => ({ id: view.obstacle.id, position: view.box.getWorldPosition(v).toArray() })),
          forecastsShown: this.forecastsShown,
          committedShown: this.agents.filter((view) => view.committed.visible).length,
          candidatesShown: this.agents.reduce((sum, view) => sum + view.candidates.filter((l) => l.visible).length, 0),
          // The hulls and planes layer: per agent, what the committed plan at this time recorded
          // (drawn whether or not the layer is shown; hullsLayerShown says whether it is).
          hulls: this.agents.map((view) => ({ plan: view.geometryPlan, planTime: view.geometryPlan < 0 ? null : this.run.plans[view.geometryPlan].t, hulls: view.hullsShown, planes: view.planesShown })),
          hullsLayerShown: this.layers.hulls.visible,
        };
      }
    }

    /// A hypothesis's mean at `dt` s after its forecast was made, linear between its points.
    function forecastMeanAt(h, dt, out) {
      const i = Math.max(0, lastAtOrBefore(h.dt, dt));
      const m = h.mean;
      if (i + 1 >= h.dt.length) return out.set(m[3 * i], m[3 * i + 1], m[3 * i + 2]);
      const w = (dt - h.dt[i]) / (h.dt[i + 1] - h.dt[i]);
      return out.set(m[3 * i] + w * (m[3 * i + 3] - m[3 * i]), m[3 * i + 1] + w * (m[3 * i + 4] - m[3 * i + 1]),
        m[3 * i + 2] + w * (m[3 * i + 5] - m[3 * i + 2]));
    }

    // ---------------------------------------------------------------------------------------------
    // The scene(s), the camera and the renderer

    const stage = document.getElementById('stage');
    const viewport = document.getElementById('viewport');
    const labelLayer = document.getElementById('labels');
    const tooltip = document.getElementById('tooltip');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor('#f7f8fa');
    viewport.appendChild(renderer.domElement);

    const views = runs.map((run, i) => new RunView(run, i));
    timings.built = performance.now();
    const bounds = new THREE.Box3();
    for (const run of runs) {
      const add = (p) => {
        for (let i = 0; i + 2 < p.length; i += 3) {
          bounds.min.set(Math.min(bounds.min.x, p[i]), Math.min(bounds.min.y, p[i + 1]), Math.min(bounds.min.z, p[i + 2]));
          bounds.max.set(Math.max(bounds.max.x, p[i]), Math.max(bounds.max.y, p[i + 1]), Math.max(bounds.max.z, p[i + 2]));
        }
      };
      for (const a of run.agents) { add(a.truth.p); add(a.goal); }
      for (const o of run.obstacles) add(o.truth.p);
      for (const b of run.layers.arenas) { add(b.center.map((c, i) => c - b.half_extent[i])); add(b.center.map((c, i) => c + b.half_extent[i])); }
    }
    if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    const centre = bounds.getCenter(new THREE.Vector3());
    const size = bounds.getSize(new THREE.Vector3());
    const extent = Math.max(size.x, size.y, size.z, 2);

    function sceneDecor(view) {
      const scene = new THREE.Scene();
      scene.add(new THREE.AmbientLight(0xffffff, 0.62));
      const sun = new THREE.DirectionalLight(0xffffff, 0.55);
      sun.position.set(0.4, -0.6, 1);
      scene.add(sun);
      const grid = new THREE.GridHelper(Math.ceil(Math.max(size.x, size.y) * 1.2 + 2), 24, '#c5cad3', '#e3e6eb');
      grid.rotation.x = Math.PI / 2;
      grid.position.set(centre.x, centre.y, Math.min(0, bounds.min.z));
      view.layers.grid.add(grid);
      const boxes = view.run.layers.arenas.length ? view.run.layers.arenas :
        [{ center: centre.toArray(), half_extent: size.clone().multiplyScalar(0.5).toArray() }];
      for (const b of boxes) {
        const wire = wireBox(b.half_extent, '#4a78b5', 0.6);
        wire.position.fromArray(b.center);
        view.layers.bounds.add(wire);
      }
      return scene;
    }
    const scenes = views.map((view) => sceneDecor(view));

    const camera = new THREE.PerspectiveCamera(40, 1, Math.max(0.02, extent / 5000), extent * 20);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;
    controls.screenSpacePanning = true;

    function placeCamera(direction) {
      const distance = extent * 1.15;
      controls.target.copy(centre);
      camera.position.copy(centre).add(direction.clone().normalize().multiplyScalar(distance));
      controls.update();
      requestRender();
    }
    const FIT = new THREE.Vector3(-0.35, -0.9, 0.55), TOP = new THREE.Vector3(0, -0.001, 1), SIDE = new THREE.Vector3(0, -1, 0.05);

    const state = { time: 0, playing: false, speed: 1, mode: 'split', follow: null, forecaster: 'followed', horizon: 1 };
    const span = [Math.min(...runs.map((r) => r.time[0])), Math.max(...runs.map((r) => r.time[1]))];
    state.time = span[0];

    function arrange() {
      const split = runs.length === 2 && state.mode === 'split';
      for (const scene of scenes) for (const view of views) scene.remove(view.group);
      views.forEach((view, i) => scenes[split ? i : 0].add(view.group));
      if (runs.length === 2) {
        views[1].setFaded(!split);
        const hide = !split && sameObstacles(runs[0], runs[1]);
        for (const key of ['obstacles', 'obstaclePaths', 'grid', 'bounds', 'staticBoxes']) views[1].layers[key].userData.shared = hide;
      }
      applyLayers();
      placeLabels();
      sideTitles(split);
      requestRender();
    }

    function sameObstacles(a, b) {
      if (a.obstacles.length !== b.obstacles.length) return false;
      return a.obstacles.every((o, i) => {
        const q = b.obstacles[i];
        return o.id === q.id && o.truth.p.length === q.truth.p.length && o.truth.p.every((x, j) => Math.abs(x - q.truth.p[j]) < 1e-6);
      });
    }

    function applyLayers() {
      for (const view of views)
        for (const layer of LAYERS) view.layers[layer.key].visible = layerOn[layer.key] && !view.layers[layer.key].userData.shared;
      labelLayer.style.display = layerOn.labels ? '' : 'none';
    }

    function sideTitles(split) {
      for (const old of stage.querySelectorAll('.side-title')) old.remove();
      if (!split) return;
      views.forEach((view, i) => {
        const title = element('div', { class: 'side-title' }, view.run.label);
        title.style.left = i === 0 ? '8px' : 'calc(50% + 8px)';
        stage.appendChild(title);
      });
    }

    let renderRequested = true;
    function requestRender() { renderRequested = true; }

    function resize() {
      const width = stage.clientWidth, height = stage.clientHeight;
      renderer.setSize(width, height, false);
      requestRender();
    }
    window.addEventListener('resize', resize);

    function halves() {
      const width = stage.clientWidth, height = stage.clientHeight;
      const split = runs.length === 2 && state.mode === 'split';
      return split ? [{ x: 0, width: width / 2, height: height, scene: 0 }, { x: width / 2, width: width / 2, height: height, scene: 1 }]
        : [{ x: 0, width: width, height: height, scene: 0 }];
    }

    function render() {
      const parts = halves();
      renderer.setScissorTest(parts.length > 1);
      for (const part of parts) {
        camera.aspect = part.width / Math.max(part.height, 1);
        camera.updateProjectionMatrix();
        renderer.setViewport(part.x, 0, part.width, part.height);
        renderer.setScissor(part.x, 0, part.width, part.height);
        renderer.render(scenes[part.scene], camera);
      }
      placeLabels();
    }

    function placeLabels() {
      const parts = halves();
      const v = new THREE.Vector3();
      views.forEach((view, i) => {
        const part = parts.length > 1 ? parts[i] : parts[0];
        camera.aspect = part.width / Math.max(part.height, 1);
        camera.updateProjectionMatrix();
        for (const agent of view.agents) {
          if (!agent.label.parentNode) labelLayer.appendChild(agent.label);
          v.copy(agent.position).project(camera);
          const visible = v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1;
          agent.label.style.display = visible ? '' : 'none';
          agent.label.style.left = (part.x + (v.x + 1) / 2 * part.width) + 'px';
          agent.label.style.top = ((1 - v.y) / 2 * part.height) + 'px';
        }
      });
    }

    // ---------------------------------------------------------------------------------------------
    // The clock

    const slider = document.getElementById('time');
    const clock = document.getElementById('clock');
    slider.min = span[0];
    slider.max = span[1];
    const steps = runs.map((r) => r.step).filter((s) => s > 0);
    slider.step = steps.length ? Math.min(...steps) : 'any';

    function forecastersOf(view) {
      const choice = state.forecaster;
      if (choice === 'all') return view.agents.map((_, a) => a);
      if (choice === 'followed') {
        if (state.follow && state.follow.run === view.index) return [state.follow.agent];
        return view.agents.length ? [0] : [];
      }
      return [Number(choice)].filter((a) => a < view.agents.length);
    }

    function setTime(t) {
      state.time = Math.min(Math.max(t, span[0]), span[1]);
      slider.value = state.time;
      for (const view of views) view.setTime(state.time, forecastersOf(view));
      clock.textContent = `t = ${state.time.toFixed(2)} s / ${span[1].toFixed(2)} s`;
      updatePlans();
      requestRender();
    }

    slider.addEventListener('input', () => { setPlaying(false); setTime(parseFloat(slider.value)); });

    const playButton = document.getElementById('play');
    function setPlaying(playing) {
      state.playing = playing;
      playButton.innerHTML = playing ? '&#10074;&#10074;' : '&#9654;';
    }
    playButton.addEventListener('click', () => {
      if (!state.playing && state.time >= span[1]) setTime(span[0]);
      setPlaying(!state.playing);
    });
    document.getElementById('speed').addEventListener('change', (event) => { state.speed = parseFloat(event.target.value); });
    window.addEventListener('keydown', (event) => {
      if (event.target.tagName === 'INPUT' && event.target.type !== 'range') return;
      if (event.code === 'Space') { event.preventDefault(); playButton.click(); }
    });

    let lastFrame = null;
    function frame(now) {
      if (state.playing && lastFrame !== null) {
        const t = state.time + (now - lastFrame) / 1000 * state.speed;
        if (t >= span[1]) setPlaying(false);
        setTime(t);
      }
      lastFrame = now;
      follow();
      if (renderRequested) {
        renderRequested = false;
        render();
      }
      requestAnimationFrame(frame);
    }

    /// Brings the camera to the followed agent, near enough to see what it sees.
    function chase(agent) {
      const range = agent.agent.perception_range || extent / 8;
      const offset = camera.position.clone().sub(controls.target);
      const distance = Math.min(offset.length(), Math.max(4, 1.4 * range));
      controls.target.copy(agent.position);
      camera.position.copy(agent.position).add(offset.setLength(distance));
      controls.update();
      requestRender();
    }

    function follow() {
      if (!state.follow) return;
      const agent = views[state.follow.run].agents[state.follow.agent];
      const delta = agent.position.clone().sub(controls.target);
      if (delta.lengthSq() < 1e-12) return;
      controls.target.add(delta);
      camera.position.add(delta);
      controls.update();
      requestRender();
    }
    controls.addEventListener('change', requestRender);

    // ---------------------------------------------------------------------------------------------
    // Panels

    function buildHeader() {
      document.getElementById('title').textContent = data.title;
      const box = document.getElementById('runs');
      views.forEach((view) => {
        const summary = view.run.summary || {};
        const entry = element('span');
        entry.appendChild(element('b', {}, view.run.label + ' '));
        entry.appendChild(element('span', { class: summary.success ? 'good' : 'bad' }, summary.success ? 'success' : 'failure'));
        entry.appendChild(element('span', { class: 'muted' }, ` · seed ${view.run.seed} · ${fixed(summary.duration, 2, ' s')}`));
        box.appendChild(entry);
      });
      if (runs.length === 2) {
        const mode = document.getElementById('mode');
        mode.hidden = false;
        for (const input of mode.querySelectorAll('input')) input.addEventListener('change', () => { state.mode = input.value; arrange(); });
      }
    }

    const layerInputs = {};  // by layer key: the checkboxes (the test interface's setLayer)
    function buildLayers() {
      const box = document.getElementById('layers');
      for (const layer of LAYERS) {
        const label = element('label');
        const input = element('input', { type: 'checkbox' });
        layerInputs[layer.key] = input;
        input.checked = layerOn[layer.key];
        if (layer.available === false) { input.disabled = true; label.className = 'disabled'; label.title = layer.missing || 'not in the run log or its pipeline'; }
        input.addEventListener('change', () => { layerOn[layer.key] = input.checked; applyLayers(); requestRender(); });
        label.append(input, ' ' + layer.name);
        box.appendChild(label);
      }
    }

    function buildCamera() {
      const followSelect = document.getElementById('follow');
      const forecaster = document.getElementById('forecaster');
      views.forEach((view, r) => view.agents.forEach((agent, a) => {
        const name = (runs.length > 1 ? view.run.label + ': ' : '') + agent.agent.name;
        followSelect.appendChild(element('option', { value: `${r}:${a}` }, name));
      }));
      forecaster.appendChild(element('option', { value: 'followed' }, 'followed agent'));
      forecaster.appendChild(element('option', { value: 'all' }, 'every agent'));
      const names = runs[0].agents.map((a) => a.name);
      names.forEach((name, a) => forecaster.appendChild(element('option', { value: String(a) }, name)));
      followSelect.addEventListener('change', () => {
        const [r, a] = followSelect.value ? followSelect.value.split(':').map(Number) : [null, null];
        state.follow = followSelect.value ? { run: r, agent: a } : null;
        setTime(state.time);
        if (state.follow) chase(views[r].agents[a]);
      });
      forecaster.addEventListener('change', () => { state.forecaster = forecaster.value; setTime(state.time); });
      const horizon = document.getElementById('horizon');
      horizon.addEventListener('change', () => { state.horizon = parseFloat(horizon.value); setTime(state.time); });
      document.getElementById('view-reset').addEventListener('click', () => placeCamera(FIT));
      document.getElementById('view-top').addEventListener('click', () => placeCamera(TOP));
      document.getElementById('view-side').addEventListener('click', () => placeCamera(SIDE));
    }

    function latencyText(latency) {
      if (!latency || !latency.count) return '–';
      return `${fixed(1000 * latency.median, 1)} / ${fixed(1000 * latency.p99, 1)}`;
    }

    function buildMetrics() {
      const box = document.getElementById('metrics');
      for (const view of views) {
        const summary = view.run.summary || {};
        const heading = element('div');
        heading.appendChild(element('b', {}, view.run.label + ': '));
        heading.appendChild(element('span', { class: summary.success ? 'good' : 'bad' }, summary.success ? 'success' : 'failure'));
        heading.appendChild(element('span', { class: 'muted' }, summary.timed_out ? ' (timed out)' : ''));
        box.appendChild(heading);
        const table = element('table');
        const head = element('tr');
        for (const name of ['agent', 'goal', 'nav s', 'clear m', 'hits', 'replans']) head.appendChild(element('th', {}, name));
        table.appendChild(head);
        const timing = (view.run.timing && view.run.timing.agents) || [];
        for (const m of summary.agents || []) {
          const row = element('tr');
          const compute = timing.find((x) => x.name === m.name);
          row.title = `${m.name}: replan latency charged (median / p99) ${latencyText(m.replan_latency)} ms` +
            (compute ? `\ncompute latency, this machine (median / p99): ${latencyText(compute.compute_latency)} ms` : '') +
            `\nmin separation from obstacles ${fixed(m.min_obstacle_separation, 2, ' m')}, from agents ${fixed(m.min_agent_separation, 2, ' m')}` +
            `\ntime in collision ${fixed(m.time_in_collision, 2, ' s')}, path ${fixed(m.path_length, 1, ' m')}, mean speed ${fixed(m.mean_velocity, 2, ' m/s')}`;
          const cells = [m.name, m.reached_goal ? '✓' : '✗', fixed(m.navigation_duration, 2),
            fixed(m.min_obstacle_clearance, 2), String(m.obstacle_collisions + m.agent_collisions),
            `${m.replans} (${m.replan_failures} kept)`];
          cells.forEach((text, i) => {
            const cell = element('td', {}, text);
            if (i === 1 || i === 4) cell.className = (i === 1 ? m.reached_goal : m.obstacle_collisions + m.agent_collisions === 0) ? 'good' : 'bad';
            row.appendChild(cell);
          });
          table.appendChild(row);
        }
        box.appendChild(table);
        box.appendChild(element('div', { class: 'muted' }, latencySummary(summary.agents || [], timing)));
      }
    }

    /// The replan latency of the run: charged on its clock, and computed on this machine, each the
    /// largest median and p99 over its agents.
    function latencySummary(agents, timing) {
      const worst = (list, key) => list.reduce((w, x) => Math.max(w, x && x.count ? x[key] : -Infinity), -Infinity);
      const charged = agents.map((m) => m.replan_latency);
      const compute = timing.map((x) => x.compute_latency);
      const text = (list) => `${fixed(1000 * worst(list, 'median'), 1)} / ${fixed(1000 * worst(list, 'p99'), 1)} ms`;
      return `replan latency, median / p99${agents.length > 1 ? ' (worst agent)' : ''}: charged ${text(charged)}` +
        (compute.length ? `; computed on the machine that ran it ${text(compute)}` : '');
    }

    function buildCollisions() {
      const box = document.getElementById('collisions');
      const marks = document.getElementById('marks');
      let any = false;
      for (const view of views) {
        const run = view.run;
        const counted = (run.summary.agents || []).reduce((s, m) => s + m.obstacle_collisions + m.agent_collisions, 0);
        for (const c of run.contacts) {
          any = true;
          const other = c.kind === 'agent' ? run.agents[c.other].name : `obstacle ${run.obstacles[c.other].id}`;
          const text = `${runs.length > 1 ? run.label + ': ' : ''}${c.start.toFixed(2)}–${c.end.toFixed(2)} s  ${run.agents[c.agent].name} touches ${other}`;
          const button = element('button', { type: 'button' }, text);
          button.addEventListener('click', () => { setPlaying(false); setTime(c.start); });
          box.appendChild(button);
          const mark = element('span', { title: text });
          mark.style.left = `${100 * (c.start - span[0]) / Math.max(span[1] - span[0], 1e-9)}%`;
          mark.addEventListener('click', () => { setPlaying(false); setTime(c.start); });
          marks.appendChild(mark);
        }
        const found = run.contacts.filter((c) => c.kind === 'obstacle').length +
          2 * run.contacts.filter((c) => c.kind === 'agent').length;
        if (counted !== found)
          box.appendChild(element('div', { class: 'muted' }, `${run.label}: the metrics count ${counted} ` +
            `collision${counted === 1 ? '' : 's'} (in continuous time; a contact between two agents counts for each); ` +
            `the logged steps (every ${run.logged_truth_step} s) show ${found}.`));
      }
      if (!any) box.appendChild(element('div', { class: 'muted' }, 'none'));
    }

    function updatePlans() {
      const box = document.getElementById('plans');
      box.textContent = '';
      views.forEach((view) => {
        const a = state.follow && state.follow.run === view.index ? state.follow.agent : 0;
        if (!view.plansOf[a]) return;
        const indices = view.plansOf[a].filter((i) => {
          const plan = view.run.plans[i];
          return plan.t >= state.time - 0.55 && plan.t <= state.time + 0.05;
        }).slice(-4);
        for (const i of indices) {
          const plan = view.run.plans[i];
          const line = element('div', { class: plan.committed ? 'committed' : 'refused' },
            (runs.length > 1 ? view.run.label + ': ' : '') + view.planText(plan));
          box.appendChild(line);
        }
      });
      if (!box.childNodes.length) box.appendChild(element('div', { class: 'muted' }, 'no plan started in the last 0.5 s'));
    }

    function buildNotes() {
      const box = document.getElementById('notes');
      for (const run of runs) {
        const text = `${run.label}: ${run.directory} (config ${run.config || '?'}, step ${run.step} s)` +
          (run.layers.note ? ` — ${run.layers.note}` : '');
        box.appendChild(element('div', {}, text));
        const thin = run.thinning;
        if (thin.forecasts > 1 || thin.committed_candidates > 1)
          box.appendChild(element('div', {}, `${run.label}: this page holds 1 in ${thin.forecasts} forecasts of each agent ` +
            `and obstacle and 1 in ${thin.committed_candidates} committed candidates of each agent (foresight view's budgets).`));
      }
      box.appendChild(element('div', {}, data.generator));
    }

    // ---------------------------------------------------------------------------------------------
    // Hover

    const raycaster = new THREE.Raycaster();
    raycaster.linePrecision = extent / 300;
    let pointer = null;
    renderer.domElement.addEventListener('mousemove', (event) => { pointer = event; hover(); });
    renderer.domElement.addEventListener('mouseleave', () => { pointer = null; tooltip.hidden = true; });

    function hover() {
      if (!pointer) return;
      const rect = renderer.domElement.getBoundingClientRect();
      const x = pointer.clientX - rect.left, y = pointer.clientY - rect.top;
      const parts = halves();
      const part = parts.find((p) => x >= p.x && x < p.x + p.width) || parts[0];
      camera.aspect = part.width / Math.max(part.height, 1);
      camera.updateProjectionMatrix();
      raycaster.setFromCamera({ x: (x - part.x) / part.width * 2 - 1, y: -(y / part.height) * 2 + 1 }, camera);
      const hits = raycaster.intersectObjects(scenes[part.scene].children, true)
        .filter((hit) => hit.object.userData.tooltip && visibleInScene(hit.object));
      const text = hits.length ? hits[0].object.userData.tooltip() : '';
      tooltip.hidden = !text;
      if (text) {
        tooltip.textContent = text;
        tooltip.style.left = Math.min(x + 14, rect.width - 300) + 'px';
        tooltip.style.top = (y + 14) + 'px';
      }
    }

    function visibleInScene(object) {
      for (let o = object; o; o = o.parent) if (!o.visible) return false;
      return true;
    }

    // ---------------------------------------------------------------------------------------------
    // Start, and the test interface

    const errors = [];
    window.addEventListener('error', (event) => errors.push(String(event.message)));
    window.foresightView = {
      ready: false,
      loadMilliseconds: null,
      timings: timings,
      errors: errors,
      span: span.slice(),
      setTime: (t) => { slider.value = t; slider.dispatchEvent(new Event('input')); return state.time; },
      setMode: (mode) => { const input = document.querySelector(`#mode input[value="${mode}"]`); input.checked = true; input.dispatchEvent(new Event('change')); },
      follow: (run, agent) => { const select = document.getElementById('follow'); select.value = `${run}:${agent}`; select.dispatchEvent(new Event('change')); },
      setLayer: (key, on) => { const input = layerInputs[key]; if (input.disabled) return false; input.checked = on; input.dispatchEvent(new Event('change')); return true; },
      time: () => state.time,
      scene: () => ({ time: state.time, mode: runs.length === 2 ? state.mode : 'single', runs: views.map((v) => v.snapshot()) }),
      canvasRect: () => { const r = renderer.domElement.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; },
      rendered: () => new Promise((resolve) => { requestRender(); requestAnimationFrame(() => requestAnimationFrame(() => resolve(true))); }),
    };

    buildHeader();
    buildLayers();
    buildCamera();
    buildMetrics();
    buildCollisions();
    buildNotes();
    timings.panels = performance.now();
    resize();
    arrange();
    placeCamera(FIT);
    setTime(span[0]);
    timings.placed = performance.now();
    render();
    renderRequested = false;
    window.foresightView.ready = true;
    window.foresightView.loadMilliseconds = timings.ready = performance.now();
    requestAnimationFrame(frame);
  }
})();
