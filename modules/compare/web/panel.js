/* The compare panel: redraws from the module's "state" (on load and on every "state" event) and
 * sends the same commands as planner-cli. Plain ES2017 for Chromium 87 (no ?. or ??). */
(function () {
  'use strict';

  var current = null;

  // The helpers every panel shares: the host's panel-kit.js.
  var kit = window.plannerPanel;
  var $ = kit.$, fmt = kit.fmt, shown = kit.shown;

  function showError(message) {
    var box = $('error');
    box.textContent = message || '';
    box.hidden = !message;
  }

  var call = kit.caller(showError);
  var refresh = kit.refresher(function (s) { return render(s); }, showError);

  function option(value, text) {
    var o = document.createElement('option');
    o.value = value;
    o.textContent = text;
    return o;
  }

  function refreshModels() {
    return window.planner.call('models.list', {}).then(function (models) {
      var a = $('model-a'), b = $('model-b');
      var keepA = a.value, keepB = b.value;
      a.textContent = '';
      b.textContent = '';
      b.appendChild(option('', '(none: mirror A)'));
      models.forEach(function (m) {
        var text = m.name + ' (' + m.vertex_count + ' vertices)';
        a.appendChild(option(m.id, text));
        b.appendChild(option(m.id, text));
      });
      if (current && current.a) keepA = current.a.id;
      if (current && current.b) keepB = current.b.id;
      if (keepA) a.value = keepA;
      if (keepB !== undefined) b.value = keepB;
      if (!keepB && models.length > 1 && !(current && current.a)) b.value = models[1].id;
      $('models-empty').hidden = models.length > 0;
      $('select').disabled = models.length === 0;
    });
  }

  var renderSteps = kit.renderSteps;

  function renderOutline(s) {
    var list = $('outline');
    list.textContent = '';
    s.outline.forEach(function (p) {
      var li = document.createElement('li');
      li.textContent = '(' + p.map(function (v) { return fmt(v * 100, 1); }).join(', ') + ') mm';
      list.appendChild(li);
    });
    $('landmark-count').textContent = s.parameters.mirror && s.parameters.mirror_plane === 'landmarks'
      ? s.landmarks_a.length + ' mirror landmarks on one side, ' + s.landmarks_b.length + ' partners on the other'
      : s.landmarks_a.length + ' landmarks on A, ' + s.landmarks_b.length + ' on B';
  }

  // Fields the surgeon changed since the last params.set: a state refresh arriving in between
  // (after a landmark load or a step change) must not put the module's older value back.
  var edited = {};

  // The module's parameter table (params.table): the form's fields, labels, units and ranges.
  var form = window.plannerParameterForm;
  var table = { parameters: [] };

  function fields() {
    return table.parameters.filter(function (p) { return !!$(form.fieldId(p.key)); });
  }

  // The fields the page does not hold already are made from the table.
  function buildForm(t) {
    table = t;
    form.generate(t, $('basic-fields'), function (p) { return p.group !== 'advanced'; });
    form.generate(t, $('advanced-fields'), function (p) { return p.group === 'advanced'; });
    form.decorate(t);
    fields().forEach(function (p) {
      var id = form.fieldId(p.key);
      ['input', 'change'].forEach(function (type) { $(id).addEventListener(type, function () { edited[id] = true; }); });
    });
  }

  function renderParameters(s) {
    var p = s.parameters;
    fields().forEach(function (f) {
      var el = $(form.fieldId(f.key));
      if (document.activeElement === el || edited[el.id] || !p.hasOwnProperty(f.key)) return;
      form.write(f, p[f.key]);
    });
    $('mirror-plane').disabled = !$('mirror').checked;
    $('run').disabled = s.busy;
  }

  function row(table, label, value) {
    var tr = document.createElement('tr');
    [label, value].forEach(function (text) {
      var td = document.createElement('td');
      td.textContent = text;
      tr.appendChild(td);
    });
    table.appendChild(tr);
  }

  function renderReport(s) {
    var table = $('report');
    table.textContent = '';
    var hist = $('histogram');
    hist.textContent = '';
    var r = s.report;
    if (!r) return;
    var d = r.distance, al = r.alignment;
    var range = d.colour_range_mm;
    $('legend-low').textContent = fmt(range[0], 1) + ' mm';
    $('legend-high').textContent = '+' + fmt(range[1], 1) + ' mm';
    var counts = d.histogram.counts, top = Math.max.apply(null, counts.concat([1]));
    counts.forEach(function (c, i) {
      var bar = document.createElement('div');
      var t = (i + 0.5) / counts.length;  // 0 = most negative, 1 = most positive
      bar.style.height = (100 * c / top) + '%';
      bar.style.background = t < 0.5 ? '#3b4cc0' : '#b40426';
      bar.style.opacity = String(0.3 + 1.4 * Math.abs(t - 0.5));
      bar.title = c + ' vertices';
      hist.appendChild(bar);
    });
    var where = d.inside_outline || d.everywhere;
    if (typeof r.volume_between_cm3 === 'number') row(table, 'Volume between, inside the outline', fmt(r.volume_between_cm3, 2) + ' cm³');
    if (typeof r.deficit_cm3 === 'number') row(table, 'Deficit against the mirrored side', fmt(r.deficit_cm3, 2) + ' cm³');
    if (r.follow_up) row(table, 'Retained of ' + fmt(r.follow_up.injected_cm3, 1) + ' cm³',
                         fmt(r.follow_up.retained_cm3, 2) + ' cm³ (' + fmt(r.follow_up.retention_percent, 0) + ' %)');
    row(table, 'Volume between, whole surface', fmt(r.volume_between_everywhere_cm3, 2) + ' cm³');
    row(table, (d.inside_outline ? 'Inside the outline' : 'Everywhere') + ': mean / RMS', fmt(where.mean_mm) + ' / ' + fmt(where.rms_mm) + ' mm');
    row(table, 'Min / max', fmt(where.min_mm) + ' / ' + fmt(where.max_mm) + ' mm');
    row(table, 'Hausdorff (both ways)', fmt(d.hausdorff_mm) + ' mm');
    row(table, 'Not covered by A', String(d.uncovered_vertices) + ' vertices (left out)');
    if (typeof al.icp_rms_mm === 'number') row(table, 'Alignment (ICP)', fmt(al.icp_rms_mm, 3) + ' mm RMS, ' + al.icp_iterations + ' iterations' + (al.icp_converged ? '' : ', NOT converged'));
    if (typeof al.landmark_rms_mm === 'number') row(table, 'Alignment (landmarks)', fmt(al.landmark_rms_mm, 2) + ' mm RMS');
    if (r.mirror && r.mirror.plane_from === 'landmarks') {
      row(table, 'Mirror plane', 'from ' + r.mirror.landmark_pairs + ' landmark pairs, ' + fmt(r.mirror.landmark_pair_rms_mm, 2) + ' mm RMS between partners');
    } else if (r.mirror) {
      row(table, 'Mirror plane', 'automatic, asymmetry ' + fmt(r.mirror.asymmetry_rms_mm, 2) + ' mm RMS');
    }
  }

  function renderBusy(s) {
    $('busy').hidden = !s.busy;
    if (s.progress) renderProgress(s.progress);
    else { $('progress').value = 0; $('progress-text').textContent = ''; }
  }

  function renderProgress(p) {
    $('progress').value = typeof p.fraction === 'number' ? p.fraction : 0;
    $('progress-text').textContent = (p.stage || '') + (typeof p.fraction === 'number' ? ' ' + Math.round(100 * p.fraction) + ' %' : '');
  }

  function render(s) {
    current = s;
    renderSteps(s);
    renderOutline(s);
    renderParameters(s);
    renderReport(s);
    renderBusy(s);
    if (s.error) showError(s.error);
    if (s.step === 1) refreshModels();
  }

  // params.set's patch: every field but the advanced ones the surgeon left alone.
  function parametersFromForm() {
    var p = {};
    fields().forEach(function (f) {
      if (f.group !== 'advanced' || edited[form.fieldId(f.key)]) p[f.key] = form.read(f);
    });
    return p;
  }

  function wire() {
    for (var k = 1; k <= 4; k++) {
      $('step-' + k).addEventListener('click', function (e) {
        call('step.go', { step: parseInt(e.target.getAttribute('data-step'), 10) }).then(refresh, shown);
      });
    }
    $('select').addEventListener('click', function () {
      var args = { a: $('model-a').value };
      if ($('model-b').value) args.b = $('model-b').value;
      call('select', args).then(refresh, shown);
    });
    $('markers-clear').addEventListener('click', function () { call('markers.clear').then(refresh, shown); });
    $('markers-load').addEventListener('click', function () { call('markers.load', { path: $('markers-path').value }).then(refresh, shown); });
    $('landmarks-a-load').addEventListener('click', function () {
      call('landmarks.load', { model: 'a', path: $('landmarks-a-path').value }).then(refresh, shown);
    });
    $('landmarks-b-load').addEventListener('click', function () {
      call('landmarks.load', { model: 'b', path: $('landmarks-b-path').value }).then(refresh, shown);
    });
    $('to-compare').addEventListener('click', function () { call('step.go', { step: 3 }).then(refresh, shown); });
    $('run').addEventListener('click', function () {
      var p;
      try { p = parametersFromForm(); } catch (e) { showError(e.message); return; }
      if (!current.b && !p.mirror) p.mirror = true;  // one model: the only comparison there is
      call('params.set', p).then(function () { edited = {}; return call('compare.start'); }).then(refresh, shown);
    });
    $('mirror').addEventListener('change', function () { $('mirror-plane').disabled = !$('mirror').checked; });
    $('cancel').addEventListener('click', function () { call('compare.cancel').then(refresh, shown); });
    $('export').addEventListener('click', function () {
      call('export', { out: $('export-dir').value }).then(function (r) {
        $('export-status').textContent = 'Written to ' + r.out;
      }, shown);
    });
  }

  // A "state" event is the whole state (the `state` command's answer): drawn as it comes.
  var onEvent = kit.events({
    state: function (s) { render(s); },
    progress: renderProgress,
    error: function (e) { showError(e.message); },
    completed: function () { refresh(); },
    cancelled: function () { refresh(); }
  });

  document.addEventListener('DOMContentLoaded', function () {
    wire();
    window.planner.ready.then(form.load).then(function (t) {
      buildForm(t);
      window.planner.onEvent(onEvent);
      return refresh();
    }).catch(function (e) { showError('Cannot reach the host: ' + (e && e.message ? e.message : e)); });
  });
})();
