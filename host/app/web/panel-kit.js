/*
 * panel-kit.js: the helpers every module panel writes the same way, served by the host at
 * /host/panel-kit.js after planner-bridge.js (Chromium 87: ES2019 at most).
 *
 *   plannerPanel.$(id)                 document.getElementById
 *   plannerPanel.fmt(x, digits)        x with `digits` decimals (2), '–' for anything not a finite number
 *   plannerPanel.caller(showError)     call(method, args): clears the error, runs the module's
 *                                      command, shows a failure through showError and rejects
 *   plannerPanel.shown()               the end of a click's promise chain: call() showed the message
 *   plannerPanel.refresher(render, showError)   refresh(): the module's "state", drawn by render
 *   plannerPanel.renderSteps(s)        buttons #step-1..4 and pages #page-1..4 from the state's
 *                                      step and steps_enabled
 */
(function () {
  'use strict';

  function fmt(x, digits) {
    return typeof x === 'number' && isFinite(x) ? x.toFixed(digits === undefined ? 2 : digits) : '–';
  }

  function caller(showError) {
    return function call(method, args) {
      showError('');
      return window.planner.call(method, args || {}).catch(function (e) {
        showError(e && e.message ? e.message : String(e));
        throw e;
      });
    };
  }

  function refresher(render, showError) {
    return function refresh() {
      return window.planner.call('state', {}).then(render, function (e) { showError(e.message); });
    };
  }

  function renderSteps(s) {
    for (var k = 1; k <= 4; k++) {
      var b = document.getElementById('step-' + k);
      b.disabled = !s.steps_enabled[k - 1];
      b.className = s.step === k ? 'current' : '';
      document.getElementById('page-' + k).hidden = s.step !== k;
    }
  }

  window.plannerPanel = {
    $: function (id) { return document.getElementById(id); },
    fmt: fmt,
    caller: caller,
    shown: function () {},
    refresher: refresher,
    renderSteps: renderSteps
  };
})();
