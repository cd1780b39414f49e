/* The fat-grafting panel: redraws from the module's "state" (on load and on every "state"
 * event) and sends the same commands as planner-cli. Plain ES2017 for Chromium 87. */
(function () {
  'use strict';

  var current = null;  // last state from the module
  var dismissedError = null;  // the module's error the surgeon has moved on from (a step change)
  var shownResultId = null;   // the result the export status line is about

  // The helpers every panel shares: the host's panel-kit.js.
  var kit = window.plannerPanel;
  var $ = kit.$, fmt = kit.fmt, shown = kit.shown;

  // The module names parameters by their command keys; the surgeon reads the form's labels.
  var FIELD_NAMES = {
    volume_cm3: 'Volume to inject', density_kg_m3: 'Fat density', stiffness_n_per_m: 'Stiffness',
    damping: 'Damping', tolerance: 'Tolerance', time_budget_s: 'Time budget', target_edge_mm: 'Refinement edge',
    gravity_direction: 'Gravity direction', max_iterations: 'Maximum iterations'
  };

  function humanise(message) {
    return String(message).replace(/\b([a-z]+(?:_[a-z0-9]+)+)\b/g, function (key) {
      return FIELD_NAMES.hasOwnProperty(key) ? FIELD_NAMES[key] : key;
    });
  }

  function showError(message) {
    var box = $('error');
    if (!message && current && current.error) dismissedError = current.error;
    box.textContent = message ? humanise(message) : '';
    box.hidden = !message;
  }

  var call = kit.caller(showError);
  var refresh = kit.refresher(function (s) { return render(s); }, showError);

  function refreshModels() {
    return window.planner.call('models.list', {}).then(function (models) {
      var list = $('models');
      list.textContent = '';
      $('models-empty').hidden = models.length > 0;
      models.forEach(function (m) {
        var li = document.createElement('li');
        var b = document.createElement('button');
        var chosen = !!(current && current.model && current.model.id === m.id);
        // The whole name (it wraps, never cut), the chosen one marked.
        b.textContent = (chosen ? '✓ ' : '') + m.name + ' (' + m.vertex_count + ' vertices)';
        b.title = m.name + ': ' + m.vertex_count + ' vertices' + (chosen ? ' (chosen)' : ' (click to choose it)');
        b.id = 'model-' + m.id;
        if (chosen) b.setAttribute('aria-current', 'true');
        b.addEventListener('click', function () { call('select_model', { model_id: m.id }).then(refresh, shown); });
        li.appendChild(b);
        if (chosen) li.className = 'selected';
        list.appendChild(li);
      });
    });
  }

  var renderSteps = kit.renderSteps;

  function renderMarkers(s) {
    var list = $('markers');
    list.textContent = '';
    s.markers.forEach(function (m, i) {
      var li = document.createElement('li');
      li.textContent = m.label + '  (' + m.position.map(function (v) { return fmt(v * 100, 1); }).join(', ') + ') mm ';
      var del = document.createElement('button');
      del.textContent = '×';
      del.title = 'Delete this marker';
      del.addEventListener('click', function () { call('markers.delete', { index: i }).then(refresh, shown); });
      li.appendChild(del);
      list.appendChild(li);
    });
    $('markers-undo').disabled = !s.can_undo;
    $('markers-redo').disabled = !s.can_redo;
    $('confirm-region').disabled = s.markers.length < 3 || s.busy;
  }

  // Fields the surgeon changed since the last params.set: a state refresh arriving in between
  // (region.ready, a suggestion, a step change) must not put the module's older value back, or
  // the simulation would run with a volume the surgeon did not see.
  var edited = {};
  var parameterFields = ['volume-cm3', 'closing', 'solver', 'gravity', 'gravity-direction', 'density-kg-m3',
    'stiffness-n-per-m', 'damping', 'tolerance', 'time-budget-s', 'target-edge-mm'];

  function setIfIdle(id, value) {
    var el = $(id);
    if (document.activeElement === el || edited[id]) return;  // do not fight the user's typing
    if (el.type === 'checkbox') el.checked = !!value; else el.value = value;
  }

  function renderParameters(s) {
    var p = s.parameters;
    setIfIdle('volume-cm3', p.volume_cm3);
    setIfIdle('closing', p.closing);
    setIfIdle('solver', p.solver);
    setIfIdle('gravity', p.gravity);
    setIfIdle('gravity-direction', p.gravity_direction.map(function (v) { return fmt(v, 2); }).join(' '));
    setIfIdle('density-kg-m3', p.density_kg_m3);
    setIfIdle('stiffness-n-per-m', p.stiffness_n_per_m);
    setIfIdle('damping', p.damping);
    setIfIdle('tolerance', p.tolerance);
    setIfIdle('time-budget-s', p.time_budget_s);
    setIfIdle('target-edge-mm', p.target_edge_mm);
    // A volume another module measured (compare's mirror: the deficit on this side), offered, never imposed.
    var sv = s.suggested_volume;
    $('suggested-volume').hidden = !sv;
    if (sv) {
      $('suggested-volume-text').textContent = 'Suggested by ' + (sv.from_module || 'another module') + ': ' + fmt(sv.volume_cm3, 2) + ' cm³';
      $('use-suggested-volume').disabled = s.busy || p.volume_cm3 === sv.volume_cm3;
    }
    var r = s.region;
    $('region-stats').textContent = r
      ? 'Region: ' + fmt(r.area_cm2) + ' cm², ' + r.interior_vertices + ' free vertices (refined to ' +
        fmt(r.target_edge_mm, 1) + ' mm), closed volume ' + fmt(r.volume_fan_cm3) + ' cm³ (fan)'
      : '';
    $('run').disabled = s.state !== 'READY';
    var slider = $('volume-slider');
    slider.disabled = s.state !== 'READY' || !r;
    if (!sliding) {
      slider.value = p.volume_cm3;
      $('volume-slider-value').textContent = fmt(p.volume_cm3, 2) + ' cm³';
    }
  }

  // The live preview: while the slider moves the module solves quick frames (it keeps only the
  // newest request); on release the exact simulation runs with the form's parameters.
  var sliding = false;

  function renderPreview(e) {
    var box = $('preview-status');
    if (e.preview) {
      var p = e.preview;
      box.textContent = 'Preview ' + fmt(p.volume_cm3, 2) + ' cm³: largest displacement ' + fmt(p.max_displacement_mm, 1) +
        ' mm (' + p.iterations + ' Newton step' + (p.iterations === 1 ? '' : 's') + ', ' + fmt(p.solve_ms, 0) + ' ms)';
    } else if (e.message) {
      box.textContent = 'No preview at ' + fmt(e.volume_cm3, 2) + ' cm³: ' + humanise(e.message);
    }
  }

  function wireSlider() {
    var slider = $('volume-slider');
    slider.addEventListener('input', function () {
      sliding = true;
      var v = parseFloat(slider.value);
      $('volume-cm3').value = v;
      $('volume-slider-value').textContent = fmt(v, 2) + ' cm³';
      window.planner.call('preview.volume', { volume_cm3: v }).catch(function (e) {
        $('preview-status').textContent = humanise(e && e.message ? e.message : String(e));
      });
    });
    slider.addEventListener('change', function () {
      sliding = false;
      $('volume-cm3').value = parseFloat(slider.value);
      var p;
      try { p = parametersFromForm(); } catch (e) { showError(e.message); return; }
      call('params.set', p).then(function () { edited = {}; return call('simulate.start'); }).then(refresh, shown);
    });
  }

  function renderReport(s) {
    var r = s.result || s.failure;
    var table = $('report');
    table.textContent = '';
    if (!r) return;
    // Liposuction (a negative volume) in its own words: what was removed, a positive number.
    // The closed patch's volume can go below zero when the skin sinks under its rim plane; it
    // is a solver's quantity, not the patient's, so a negative one is never shown.
    var removal = r.procedure === 'liposuction' || (typeof r.requested_cm3 === 'number' && r.requested_cm3 < 0);
    var closedRow = function (label, v) { return typeof v === 'number' && v >= 0 ? [[label, fmt(v, 3) + ' cm³']] : []; };
    var rows = [['Status', r.status], ['Region area', fmt(r.area_cm2) + ' cm²']];
    if (removal) {
      rows.push(['Procedure', 'liposuction']);
      rows.push(['Requested removal', fmt(-r.requested_cm3) + ' cm³']);
      rows.push(['Removed', fmt(typeof r.removed_cm3 === 'number' ? r.removed_cm3 : -r.injected_cm3, 3) + ' cm³']);
    } else {
      rows.push(['Requested', fmt(r.requested_cm3) + ' cm³']);
      rows.push(['Injected', fmt(r.injected_cm3, 3) + ' cm³']);
    }
    rows = rows.concat(closedRow('Closed volume before', r.volume_before_cm3),
                       closedRow('Closed volume after', r.volume_after_cm3));
    rows = rows.concat([
      ['Largest displacement', fmt(r.max_displacement_mm, 1) + ' mm'],
      ['Internal pressure', fmt(r.pressure_pa, 0) + ' Pa'],
      ['Solver', r.solver + ', ' + r.iterations + ' iterations, ' + fmt(r.seconds, 3) + ' s'],
      ['Residual', typeof r.residual === 'number' ? r.residual.toExponential(2) : '–']
    ]);
    if (r.message) rows.push(['Note', r.message]);
    rows.forEach(function (row) {
      var tr = document.createElement('tr');
      row.forEach(function (text) {
        var td = document.createElement('td');
        td.textContent = text;
        tr.appendChild(td);
      });
      table.appendChild(tr);
    });
  }

  function renderBusy(s) {
    $('busy').hidden = !s.busy;
    $('busy-label').textContent = s.job === 'region' ? 'Building the region…' : 'Simulating…';
    if (s.progress) renderProgress(s.progress);
    else { $('progress').value = 0; $('progress-text').textContent = ''; }
  }

  function renderProgress(p) {
    $('progress').value = typeof p.fraction === 'number' ? p.fraction : 0;
    var parts = [];
    if (typeof p.fraction === 'number') parts.push(Math.round(100 * p.fraction) + ' %');
    if (p.stage) parts.push(p.stage);
    if (typeof p.iteration === 'number') parts.push('iteration ' + p.iteration);
    if (typeof p.volume_cm3 === 'number') parts.push(fmt(p.volume_cm3, 2) + ' cm³');
    $('progress-text').textContent = parts.join(', ');
  }

  function render(s) {
    current = s;
    renderSteps(s);
    renderMarkers(s);
    renderParameters(s);
    renderReport(s);
    renderBusy(s);
    // The last preview frame (the state keeps it: a panel loaded after it still says it).
    if (s.preview) renderPreview({ preview: s.preview });
    else if (!sliding) $('preview-status').textContent = '';
    // The module keeps its last error until the next job: shown once, not again on every redraw
    // after the surgeon moved to another step.
    if (!s.error) dismissedError = null;
    else if (s.error !== dismissedError) showError(s.error);
    // "Written to ..." belongs to the result it exported.
    if (s.result_model_id !== shownResultId) {
      shownResultId = s.result_model_id;
      $('export-status').textContent = '';
    }
    if (s.step === 1) refreshModels();
  }

  function number(id) { return parseFloat($(id).value); }

  function parametersFromForm() {
    var dir = $('gravity-direction').value.trim().split(/[\s,]+/).map(parseFloat);
    var p = {
      volume_cm3: number('volume-cm3'),
      closing: $('closing').value,
      solver: $('solver').value,
      gravity: $('gravity').checked,
      density_kg_m3: number('density-kg-m3'),
      stiffness_n_per_m: number('stiffness-n-per-m'),
      damping: number('damping'),
      tolerance: number('tolerance'),
      time_budget_s: number('time-budget-s')
    };
    if (dir.length === 3 && dir.every(isFinite)) p.gravity_direction = dir;
    var units = { volume_cm3: ' (cm³)', density_kg_m3: ' (kg/m³)', stiffness_n_per_m: ' (N/m)', time_budget_s: ' (s)' };
    for (var k in p) {
      if (typeof p[k] === 'number' && !isFinite(p[k])) throw new Error(k + ' must be a number' + (units[k] || ''));
    }
    return p;
  }

  function wire() {
    for (var k = 1; k <= 4; k++) {
      $('step-' + k).addEventListener('click', function (e) {
        $('markers-status').textContent = '';
        call('step.go', { step: parseInt(e.target.getAttribute('data-step'), 10) }).then(refresh, shown);
      });
    }
    $('markers-undo').addEventListener('click', function () { call('markers.undo').then(refresh, shown); });
    $('markers-redo').addEventListener('click', function () { call('markers.redo').then(refresh, shown); });
    $('markers-clear').addEventListener('click', function () { call('markers.clear').then(refresh, shown); });
    $('markers-load').addEventListener('click', function () {
      var file = $('markers-path').value;
      $('markers-status').textContent = '';
      call('markers.load', { path: file }).then(function (r) {
        $('markers-status').textContent = 'Loaded ' + r.markers.length + ' markers from ' + file;
        return refresh();
      }, shown);
    });
    $('markers-save').addEventListener('click', function () {
      var file = $('markers-path').value;
      $('markers-status').textContent = '';
      call('markers.save', { path: file }).then(function (r) {
        $('markers-status').textContent = 'Saved ' + r.markers.length + ' markers to ' + file + ' (mm)';
        return refresh();
      }, shown);
    });
    // Ctrl+Z / Ctrl+Shift+Z (Ctrl+Y) undo and redo marker changes while the panel has the
    // keyboard, except in a text field, where they edit the text.
    document.addEventListener('keydown', function (e) {
      if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
      var tag = document.activeElement && document.activeElement.tagName;
      if (tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT') return;
      var key = e.key.toLowerCase();
      var redo = key === 'y' || (key === 'z' && e.shiftKey);
      if (key !== 'z' && key !== 'y') return;
      e.preventDefault();
      call(redo ? 'markers.redo' : 'markers.undo').then(refresh, shown);
    });
    // A click on the banner dismisses it.
    $('error').addEventListener('click', function () { showError(''); });
    $('confirm-region').addEventListener('click', function () {
      var edge = number('target-edge-mm');
      call('region.confirm', isFinite(edge) ? { target_edge_mm: edge } : {}).then(refresh, shown);
    });
    $('run').addEventListener('click', function () {
      var p;
      try { p = parametersFromForm(); } catch (e) { showError(e.message); return; }
      call('params.set', p).then(function () { edited = {}; return call('simulate.start'); }).then(refresh, shown);
    });
    $('cancel').addEventListener('click', function () { call('simulate.cancel').then(refresh, shown); });
    $('use-suggested-volume').addEventListener('click', function () {
      delete edited['volume-cm3'];  // the surgeon chose the suggestion over what was typed
      call('volume.use_suggested').then(refresh, shown);
    });
    parameterFields.forEach(function (id) {
      ['input', 'change'].forEach(function (type) { $(id).addEventListener(type, function () { edited[id] = true; }); });
    });
    $('discard').addEventListener('click', function () { call('discard').then(refresh, shown); });
    $('export').addEventListener('click', function () {
      call('export', { out: $('export-dir').value }).then(function (r) {
        $('export-status').textContent = 'Written to ' + r.out;
      }, shown);
    });
  }

  function wireReport() {
    // The host writes the report (its views, the patient from the session): the panel only asks.
    $('report-pdf').addEventListener('click', function () { call('host.report', {}).then(null, shown); });
  }

  // A "state" event is the whole state (the `state` command's answer): drawn as it comes.
  var onEvent = kit.events({
    state: function (s) { render(s); },
    progress: renderProgress,
    preview: renderPreview,
    error: function (e) { showError(e.message); },
    completed: function () { refresh(); },
    'region.ready': function () { refresh(); },
    cancelled: function () { refresh(); },
    // A model opened (or removed, renamed) in the host after the panel drew its list.
    'host.models_changed': function () { if (current && current.step === 1) refreshModels(); }
  });

  document.addEventListener('DOMContentLoaded', function () {
    wire();
    wireReport();
    wireSlider();
    window.planner.ready.then(function () {
      window.planner.onEvent(onEvent);
      return refresh();
    }).catch(function (e) { showError('Cannot reach the host: ' + (e && e.message ? e.message : e)); });
  });
})();
