// The tmpl-module panel: draws the module's state, sends the scale and x (Chromium 87: no ?. or ??).
(function () {
  'use strict';
  var kit = window.plannerPanel, $ = kit.$;

  function showError(message) {
    $('error').textContent = message;
    $('error').hidden = !message;
  }
  var call = kit.caller(showError);

  function render(s) {
    if (document.activeElement !== $('scale')) $('scale').value = s.parameters.scale;
    $('y').textContent = s.last ? kit.fmt(s.last.y) : '–';
  }

  $('scale').addEventListener('change', function () {
    call('params.set', { scale: Number($('scale').value) }).catch(kit.shown);
  });
  $('compute').addEventListener('click', function () {
    call('compute', { x: Number($('x').value) }).catch(kit.shown);
  });

  window.planner.ready.then(function () {
    window.planner.onEvent(kit.events({ state: render }));
    return kit.refresher(render, showError)();
  });
})();
