/*
 * panel-kit.js: the helpers every module panel writes the same way, served by the host at
 * /host/panel-kit.js after planner-bridge.js (Chromium 87: ES2019 at most).
 *
 *   plannerPanel.$(id)                 document.getElementById
 *   plannerPanel.fmt(x, digits)        x with `digits` decimals (2), '–' for anything not a finite number
 *   plannerPanel.caller(showError)     call(method, args): clears the error, runs the module's
 *                                      command, shows a failure through showError and rejects
 *   plannerPanel.shown()               the end of a click's promise chain: call() showed the message
 *   plannerPanel.refresher(render, showError)   refresh(): the module's "state" command, read by
 *                                      readState and drawn by render (a malformed one is shown)
 *   plannerPanel.readState(x)          the module's state from the `state` command's answer or a
 *                                      `state` event (one shape, docs/WRITING_A_MODULE.md): {state,
 *                                      ...the module's fields} without "type"; null if it is none
 *   plannerPanel.events(handlers)      planner.onEvent's handler, each event read once: a "state"
 *                                      event to handlers.state(readState(e)), any other to
 *                                      handlers[e.type](e), else to handlers.other(e) if given;
 *                                      an event without a string type is dropped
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

  var STATE_NAMES = ['NULL', 'READY', 'PROCESS', 'COMPLETE', 'RESET', 'DELETE'];

  function readState(x) {
    if (!x || typeof x !== 'object' || Array.isArray(x) || STATE_NAMES.indexOf(x.state) < 0) return null;
    var s = {};
    Object.keys(x).forEach(function (k) { if (k !== 'type') s[k] = x[k]; });
    return s;
  }

  function refresher(render, showError) {
    return function refresh() {
      return window.planner.call('state', {}).then(function (answer) {
        var s = readState(answer);
        if (!s) {
          showError('The module answered "state" without a state name: ' + JSON.stringify(answer).slice(0, 200));
          return undefined;
        }
        return render(s);
      }, function (e) { showError(e.message); });
    };
  }

  function events(handlers) {
    var own = function (type) { return Object.prototype.hasOwnProperty.call(handlers, type); };
    return function onEvent(e) {
      if (!e || typeof e !== 'object' || typeof e.type !== 'string') return;
      if (e.type === 'state') {
        var s = readState(e);
        if (s && own('state')) handlers.state(s);
        return;
      }
      if (own(e.type)) handlers[e.type](e);
      else if (own('other')) handlers.other(e);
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
    readState: readState,
    events: events,
    renderSteps: renderSteps
  };
})();
