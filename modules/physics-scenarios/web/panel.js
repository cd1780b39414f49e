/* The physics scenes panel: the scene, play / pause / step / reset and the speed go to the module
 * (scene.* commands); the clock and the rates are polled from scene.state while the panel is open.
 * The view draws the frames (view.scene events); none of them come here. ES2017 for Chromium 87. */
(function () {
  'use strict';

  var kit = window.plannerPanel;
  var $ = kit.$, fmt = kit.fmt, shown = kit.shown;
  var POLL_MS = 250;

  function showError(message) {
    var box = $('error');
    box.textContent = message || '';
    box.hidden = !message;
  }

  var call = kit.caller(showError);
  var speedTyping = false;  // the slider is being dragged: a poll does not put it back

  function render(s) {
    if (!s || !s.scene) return;
    if ($('scene').value !== s.scene && document.activeElement !== $('scene')) $('scene').value = s.scene;
    $('state-text').textContent = s.playing ? (s.play_for_s > 0 ? 'playing (for ' + fmt(s.play_for_s, 1) + ' s)' : 'playing')
      : (s.finite ? 'paused' : 'stopped: the simulation diverged (reset)');
    $('time-text').textContent = fmt(s.time_s, 2) + ' s';
    $('steps-text').textContent = String(s.step) + ' (dt ' + fmt(s.dt_s * 1000, 1) + ' ms)';
    // Paused after a play: that play's averages (the live rates are 0 once the clock stops).
    var last = !s.playing && s.last_play && s.last_play.seconds > 0 ? s.last_play : null;
    var suffix = last ? ' (last play, ' + fmt(last.seconds, 1) + ' s)' : '';
    $('fps-text').textContent = fmt(last ? last.frames_per_second : s.frames_per_second, 1) + suffix;
    $('sps-text').textContent = fmt(last ? last.steps_per_second : s.steps_per_second, 1) + suffix;
    $('step-ms-text').textContent = fmt(s.step_ms, 1) + ' ms';
    $('energy-text').textContent = fmt(s.energy_j, 1) + ' J';
    var parts = [];
    if (s.particles) parts.push(s.particles + ' particles');
    if (s.mesh_vertices) parts.push(s.mesh_vertices + ' mesh vertices');
    $('count-text').textContent = parts.join(', ') || '–';
    if (!speedTyping) {
      $('speed').value = String(s.speed);
    }
    $('speed-text').textContent = fmt(speedTyping ? parseFloat($('speed').value) : s.speed, 2) + '×';
    $('play').disabled = s.playing || !s.finite;
    $('pause').disabled = !s.playing;
  }

  function command(method, args) {
    return call(method, args).then(render, shown);
  }

  function poll() {
    window.planner.call('scene.state', {}).then(function (s) {
      if (s && s.scene) render(s);
    }, function () { /* the module is busy or gone: the next poll tries again */ });
  }

  $('scene').addEventListener('change', function () { command('scene.select', { scenario: $('scene').value }); });
  $('play').addEventListener('click', function () { command('scene.play', {}); });
  $('pause').addEventListener('click', function () { command('scene.pause', {}); });
  $('step').addEventListener('click', function () { command('scene.step', {}); });
  $('reset').addEventListener('click', function () { command('scene.reset', {}); });
  $('speed').addEventListener('input', function () {
    speedTyping = true;
    $('speed-text').textContent = fmt(parseFloat($('speed').value), 2) + '×';
  });
  $('speed').addEventListener('change', function () {
    command('scene.speed', { factor: parseFloat($('speed').value) }).then(function () { speedTyping = false; });
  });

  window.planner.onEvent(function (e) {
    if (e.type === 'scene.paused') render(e.status);
    else if (e.type === 'error') showError(e.message);
  });

  // Opening the panel shows a scene at once (the one the module plays, else the first).
  window.planner.ready.then(function () {
    return window.planner.call('scene.state', {});
  }).then(function (s) {
    if (s && s.scene) render(s);
    else return command('scene.select', { scenario: $('scene').value });
  }).then(function () {
    setInterval(poll, POLL_MS);
  }, function (e) { showError(e && e.message ? e.message : String(e)); });
})();
