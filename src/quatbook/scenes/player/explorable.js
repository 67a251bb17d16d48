/* The book's player for scenes and explorables (quatbook.scenes.explorable).
 *
 * It draws a scene with vtk.js from a states file written at build time and looks up the state of
 * the values the reader chooses. It computes no geometry: every point, matrix, label anchor, message
 * and plot comes from the file (the numeric core, in Python); vtk.js applies the matrices.
 *
 *   window.quatbookExplore(figure)   open the explorable figure (.quatbook-explorable), once
 *   window.quatbookPlayScene(el, url) draw a scene without parameters into el (player.html)
 *   window.quatbookPlayers[name]     the open players: .set(name, index), .drawn() (for tests)
 */
(function () {
  "use strict";
  if (window.quatbookExplore) return;
  var here = (document.currentScript && document.currentScript.src) || "";
  var base = here.replace(/[^/]*$/, "");
  var vtkPromise = null;
  window.quatbookPlayers = window.quatbookPlayers || {};

  function loadVtk() {
    if (window.vtk) return Promise.resolve(window.vtk);
    if (!vtkPromise) {
      vtkPromise = new Promise(function (resolve, reject) {
        var s = document.createElement("script");
        s.src = base + "vtk.js";
        s.onload = function () { resolve(window.vtk); };
        s.onerror = function () { reject(new Error("could not load " + s.src)); };
        document.head.appendChild(s);
      });
    }
    return vtkPromise;
  }

  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) {
      if (k === "text") e.textContent = attrs[k]; else e.setAttribute(k, attrs[k]);
    });
    if (parent) parent.appendChild(e);
    return e;
  }

  /* Row of an element's table for the current indices: its parameters in order, the last fastest. */
  function row(entry, sizes, idx) {
    var k = 0;
    entry.depends.forEach(function (d) { k = k * sizes[d] + idx[d]; });
    return entry.table[k];
  }

  function Player(container, data) {
    var vtk = window.vtk, self = this;
    this.data = data;
    this.sizes = {};
    this.index = {};
    data.parameters.forEach(function (p) {
      self.sizes[p.name] = p.values.length;
      self.index[p.name] = p.default;
    });
    container.classList.add("quatbook-player");
    container.style.aspectRatio = data.size[0] + " / " + data.size[1];
    var view = el("div", { "class": "quatbook-player-gl" }, container);
    this.labelLayer = el("div", { "class": "quatbook-player-labels", "aria-hidden": "true" },
                         container);
    this.container = container;
    var grw = vtk.Rendering.Misc.vtkGenericRenderWindow.newInstance({
      background: [1, 1, 1], listenWindowResize: true });
    grw.setContainer(view);
    grw.resize();
    this.grw = grw;
    this.renderer = grw.getRenderer();
    this.renderWindow = grw.getRenderWindow();
    this.geometryCache = {};
    this.actors = {};
    data.meshes.forEach(function (m) {
      var mapper = vtk.Rendering.Core.vtkMapper.newInstance();
      var actor = vtk.Rendering.Core.vtkActor.newInstance();
      actor.setMapper(mapper);
      var prop = actor.getProperty();
      prop.setColor(m.color[0], m.color[1], m.color[2]);
      prop.setOpacity(m.opacity);
      prop.setLineWidth(m.lineWidth);
      prop.setInterpolationToPhong();
      prop.setAmbient(0.15);
      prop.setDiffuse(0.85);
      prop.setSpecular(0.1);
      self.renderer.addActor(actor);
      self.actors[m.key] = { actor: actor, mapper: mapper, spec: m, geometry: null };
    });
    /* Labels: HTML at the projection of their anchors, placed on every render. */
    this.labelEls = data.labels.map(function (l) {
      var span = el("span", { "class": "quatbook-player-label" }, self.labelLayer);
      span.style.color = l.color;
      return span;
    });
    this.anchorData = vtk.Common.DataModel.vtkPolyData.newInstance();
    var anchorMapper = vtk.Rendering.Core.vtkPixelSpaceCallbackMapper.newInstance();
    anchorMapper.setInputData(this.anchorData);
    anchorMapper.setCallback(function (coords, camera, aspect, depth, size) {
      self.placeLabels(coords, size);
    });
    var anchorActor = vtk.Rendering.Core.vtkActor.newInstance();
    anchorActor.setMapper(anchorMapper);
    this.renderer.addActor(anchorActor);
    var cam = this.renderer.getActiveCamera();
    var c = data.camera;
    cam.setPosition(c.position[0], c.position[1], c.position[2]);
    cam.setFocalPoint(c.focalPoint[0], c.focalPoint[1], c.focalPoint[2]);
    cam.setViewUp(c.viewUp[0], c.viewUp[1], c.viewUp[2]);
    cam.setViewAngle(c.viewAngle);
    this.camera0 = c;
    this.apply();
    this.renderer.resetCameraClippingRange();
    this.render();
  }

  Player.prototype.polydata = function (id) {
    if (this.geometryCache[id]) return this.geometryCache[id];
    var vtk = window.vtk, g = this.data.geometries[id];
    var pd = vtk.Common.DataModel.vtkPolyData.newInstance();
    pd.getPoints().setData(Float32Array.from(g.points), 3);
    ["polys", "lines", "strips", "verts"].forEach(function (kind) {
      if (g[kind]) pd["get" + kind[0].toUpperCase() + kind.slice(1)]().setData(Uint32Array.from(g[kind]));
    });
    if (g.normals) {
      pd.getPointData().setNormals(vtk.Common.Core.vtkDataArray.newInstance({
        name: "Normals", numberOfComponents: 3, values: Float32Array.from(g.normals) }));
    }
    this.geometryCache[id] = pd;
    return pd;
  };

  /* Put every element in the state of the current indices. */
  Player.prototype.apply = function () {
    var self = this, data = this.data, sizes = this.sizes, idx = this.index;
    Object.keys(this.actors).forEach(function (key) {
      var a = self.actors[key], m = a.spec, id = row(m, sizes, idx);
      if (id < 0) { a.actor.setVisibility(false); a.geometry = -1; return; }
      a.actor.setVisibility(true);
      if (a.geometry !== id) { a.mapper.setInputData(self.polydata(id)); a.geometry = id; }
      if (m.transform) {
        var r = row(data.transforms[m.transform], sizes, idx);
        /* vtk.js takes the 4x4 matrix in column-major order; r is [R | t], 3x4 row-major. */
        a.actor.setUserMatrix(Float64Array.from([r[0], r[4], r[8], 0, r[1], r[5], r[9], 0,
                                                 r[2], r[6], r[10], 0, r[3], r[7], r[11], 1]));
        a.matrix = r;
      }
    });
    this.labelRows = data.labels.map(function (l) { return row(l, sizes, idx); });
    var anchors = [];
    this.labelRows.forEach(function (r) {
      if (r) anchors.push(r[0][0], r[0][1], r[0][2]); else anchors.push(0, 0, 0);
    });
    this.anchorData.getPoints().setData(Float32Array.from(anchors), 3);
    this.anchorData.modified();
    this.labelEls.forEach(function (span, i) {
      var r = self.labelRows[i];
      span.textContent = r ? r[1] : "";
      span.hidden = !r;
    });
    if (this.onstate) this.onstate();
  };

  /* How far a label may step aside to clear the labels placed before it: up to LABEL_STEPS of its height up
     or down, and by its width to either side. */
  var LABEL_STEPS = 3;
  var LABEL_MOVES = (function () {
    var moves = [];
    for (var side = -1; side <= 1; side++) {
      for (var step = -LABEL_STEPS; step <= LABEL_STEPS; step++) moves.push([side, step]);
    }
    return moves;
  })();

  function clamp(v, lo, hi) { return Math.min(Math.max(v, lo), Math.max(lo, hi)); }

  function overlapping(a, b) {
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
  }

  Player.prototype.placeLabels = function (coords, size) {
    var w = this.container.clientWidth, h = this.container.clientHeight;
    var sx = w / size[0], sy = h / size[1], scale = w / this.data.size[0];
    var self = this, spots = [];
    this.labelEls.forEach(function (span, i) {
      var p = coords[i];
      if (!p || span.hidden || !span.textContent) return;
      /* pyvista's font size in points draws glyphs about 0.75 of that in pixels */
      span.style.fontSize = Math.max(13, 0.8 * self.data.labels[i].fontSize * scale).toFixed(1) + "px";
      spots.push({ span: span, order: i, x: p[0] * sx, y: h - p[1] * sy,
                   half: span.offsetWidth / 2 + 2, tall: span.offsetHeight + 2,
                   fixed: (self.data.labels[i].depends || []).length === 0 });
    });
    /* Each label is centred above its anchor, but kept whole inside the view (an anchor near the edge, the
       Hopf fibre's top at some base points, would otherwise cut its label off) and clear of the labels placed
       before it: those that move with the parameters (a point's name) first, then the fixed captions (the
       sphere's "turns by 180°"), which give way. A label that would cover one placed before it takes the
       nearest clear place among LABEL_MOVES (the gimbal's axes' names crowd near the lock); if none is
       clear, it stays above its anchor. */
    spots.sort(function (a, b) { return (a.fixed - b.fixed) || (a.order - b.order); });
    var placed = [];
    spots.forEach(function (s) {
      var moves = LABEL_MOVES.slice().sort(function (a, b) {
        return Math.hypot(2 * s.half * a[0], s.tall * a[1]) - Math.hypot(2 * s.half * b[0], s.tall * b[1]);
      });
      var box = null;
      for (var k = 0; k < moves.length; k++) {
        var x = clamp(s.x + 2 * s.half * moves[k][0], s.half, w - s.half);
        var y = clamp(s.y + s.tall * moves[k][1], s.tall, h - 2);
        var candidate = [x - s.half, y - s.tall, x + s.half, y];
        if (k === 0) box = candidate;
        if (!placed.some(function (other) { return overlapping(candidate, other); })) {
          box = candidate;
          break;
        }
      }
      placed.push(box);
      s.span.style.left = ((box[0] + box[2]) / 2).toFixed(1) + "px";
      s.span.style.top = box[3].toFixed(1) + "px";
    });
  };

  Player.prototype.render = function () { this.renderWindow.render(); };

  Player.prototype.set = function (name, i) {
    this.index[name] = i;
    this.apply();
    this.render();
  };

  Player.prototype.resetView = function () {
    var c = this.camera0, cam = this.renderer.getActiveCamera();
    cam.setPosition(c.position[0], c.position[1], c.position[2]);
    cam.setFocalPoint(c.focalPoint[0], c.focalPoint[1], c.focalPoint[2]);
    cam.setViewUp(c.viewUp[0], c.viewUp[1], c.viewUp[2]);
    this.renderer.resetCameraClippingRange();
    this.render();
  };

  /* What is drawn now, read back from vtk.js (for tests and curious readers). */
  Player.prototype.drawn = function () {
    var self = this, out = { index: {}, values: {}, meshes: {}, labels: [], message: null };
    this.data.parameters.forEach(function (p) {
      out.index[p.name] = self.index[p.name];
      out.values[p.name] = p.values[self.index[p.name]];
    });
    Object.keys(this.actors).forEach(function (key) {
      var a = self.actors[key];
      out.meshes[key] = { visible: a.actor.getVisibility(), bounds: a.actor.getBounds(),
                          matrix: a.matrix || null,
                          points: a.geometry >= 0 ? Array.from(a.mapper.getInputData().getPoints().getData()) : null };
    });
    this.labelEls.forEach(function (span, i) {
      var r = self.labelRows[i];
      out.labels.push({ text: span.textContent, anchor: r ? r[0] : null, hidden: span.hidden,
                        left: parseFloat(span.style.left), top: parseFloat(span.style.top) });
    });
    out.data = {};
    Object.keys(this.data.values).forEach(function (k) {
      out.data[k] = row(self.data.values[k], self.sizes, self.index);
    });
    return out;
  };

  /* ------------------------------------------------------------------ the explorable figure */
  /* The figure's words: its data-ui (the edition's language, written by the package) or English. */
  function ui(figure, key, english) {
    try {
      var texts = JSON.parse(figure.dataset.ui || "{}");
      return texts[key] || english;
    } catch (e) { return english; }
  }

  function buildControls(figure, player) {
    var data = player.data, name = figure.dataset.scene;
    var box = el("div", { "class": "quatbook-explorable-controls", role: "group",
                          "aria-label": ui(figure, "parameters", "Parameters of the figure") });
    var message = figure.querySelector(".quatbook-explorable-message");
    data.parameters.forEach(function (p) {
      var id = "qb-" + name + "-" + p.name;
      var wrap = el("div", { "class": "quatbook-explorable-control" }, box);
      el("label", { "for": id, text: p.label }, wrap);
      var input = el("input", { type: "range", id: id, min: 0, max: p.values.length - 1, step: 1,
                                value: p.default, "data-param": p.name,
                                "aria-valuetext": p.texts[p.default] }, wrap);
      var out = el("output", { "for": id, text: p.texts[p.default] }, wrap);
      function show(i) {
        input.value = i;
        input.setAttribute("aria-valuetext", p.texts[i]);
        out.textContent = p.texts[i];
        player.set(p.name, i);
      }
      input.addEventListener("input", function () { show(parseInt(input.value, 10)); });
      if (p.play) {
        /* Started by the reader only; nothing plays by itself (also for reduced motion). */
        var playText = ui(figure, "play", "Play"), pauseText = ui(figure, "pause", "Pause");
        var play = el("button", { type: "button", "aria-pressed": "false", text: playText }, wrap);
        var timer = null;
        play.addEventListener("click", function () {
          if (timer) {
            clearInterval(timer); timer = null;
            play.textContent = playText; play.setAttribute("aria-pressed", "false");
            return;
          }
          play.textContent = pauseText; play.setAttribute("aria-pressed", "true");
          timer = setInterval(function () {
            show((parseInt(input.value, 10) + 1) % p.values.length);
          }, 150);
        });
      }
    });
    var reset = el("button", { type: "button", text: ui(figure, "reset", "Reset view") }, box);
    reset.addEventListener("click", function () { player.resetView(); });
    player.onstate = function () {
      if (data.messages && message) {
        var text = row(data.messages, player.sizes, player.index);
        if (message.textContent !== text) message.textContent = text;
      }
      Object.keys(data.plots).forEach(function (key) {
        var svg = figure.querySelector('svg[data-plot="' + key + '"]');
        if (!svg) return;
        data.plots[key].series.forEach(function (s, i) {
          var line = svg.querySelector('[data-series="' + i + '"]');
          if (line) line.setAttribute("points", row(s, player.sizes, player.index));
        });
      });
    };
    player.onstate();
    return box;
  }

  /* The data files are gzipped JSON (written so by the build, whatever the server does). */
  function fetchJSON(url) {
    return fetch(url).then(function (r) {
      if (!r.ok) throw new Error(url + ": HTTP " + r.status);
      if (!/\.gz$/.test(url)) return r.json();
      return new Response(r.body.pipeThrough(new DecompressionStream("gzip"))).json();
    });
  }

  window.quatbookExplore = function (figure) {
    var button = figure.querySelector(".quatbook-explore");
    if (figure.dataset.open === "true") return;
    figure.dataset.open = "true";
    if (button) { button.disabled = true; button.textContent = ui(figure, "loading", "Loading…"); }
    Promise.all([loadVtk(), fetchJSON(figure.dataset.states)]).then(function (res) {
      var data = res[1];
      var view = figure.querySelector(".quatbook-explorable-view");
      var img = view.querySelector("img");
      var stage = el("div", { "class": "quatbook-explorable-stage", role: "img",
                              "aria-label": ui(figure, "view", "Interactive 3D view: {alt}")
                                .replace("{alt}", img ? img.alt : "") });
      view.appendChild(stage);
      if (img) img.classList.add("quatbook-explorable-still");
      var player = new Player(stage, data);
      window.quatbookPlayers[figure.dataset.scene] = player;
      var controls = buildControls(figure, player);
      figure.insertBefore(controls, figure.querySelector(".quatbook-explorable-main"));
      if (button) { button.hidden = true; }
      figure.dataset.ready = "true";
      var first = controls.querySelector("input");
      if (first) first.focus();
    }).catch(function (err) {
      figure.dataset.open = "false";
      if (button) {
        button.disabled = false;
        button.textContent = ui(figure, "failed", "Could not load the explorable ({error})")
          .replace("{error}", err.message);
      }
    });
  };

  /* A scene without parameters, filling el (player.html). */
  window.quatbookPlayScene = function (elem, url) {
    return Promise.all([loadVtk(), fetchJSON(url)]).then(function (res) {
      var player = new Player(elem, res[1]);
      window.quatbookPlayers[url] = player;
      return player;
    });
  };
})();
