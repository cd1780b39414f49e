// Panel tests in headless Chromium over the WebSocket bridge. Usage: node run-panel-tests.js BUILD_DIR
// Exit 0 when every test passed or was skipped (a module not built), 1 otherwise.
'use strict';
const fs = require('fs');
const path = require('path');
const { startPanelServer, openPanel, check } = require('./harness');

const buildDir = path.resolve(process.argv[2] || process.env.PLANNER_BUILD_DIR || path.join(__dirname, '../../../../build'));
const sourceDir = path.resolve(__dirname, '../../..');
const phantom = path.join(sourceDir, 'resources/models/phantom-head.ply');
const sharedHead = path.resolve(sourceDir, '../shared/models/lee-perry-smith-head.ply');
const headScan = fs.existsSync(sharedHead) ? sharedHead : phantom;
// How each file is loaded: the phantom is in mm; one unit of the shared scan is about 0.5 dm.
const headScanLoad = headScan === sharedHead ? { units: 'dm', scale: 0.5 } : { units: 'mm' };

const tests = [];
function test(name, fn) { tests.push({ name, fn }); }
class Skip extends Error {}

// The host's own bridge, through a real panel: calls, events, errors.
test('host bridge: the view-demo panel talks to its module', async () => {
  const modulePath = path.join(buildDir, 'test-fixtures/gui-modules');
  if (!fs.existsSync(path.join(modulePath, 'libview-demo.so'))) throw new Skip('fixture_view_demo not built');
  const server = await startPanelServer(buildDir, { module: 'view-demo', model: phantom, modulePath });
  const panel = await openPanel(server.url);
  try {
    await panel.page.waitForFunction(() => /state READY, 0 markers/.test(document.body.textContent), null, { timeout: 20000 });
    const added = await panel.call('markers.add', { model_id: server.modelId, position: [0.1, 0.2, 0.3], triangle: 1 });
    check(added.ok && added.result.count === 1, 'markers.add through planner.call: ' + JSON.stringify(added));
    // The panel redraws from the module's "markers" event.
    await panel.page.waitForFunction(() => /1 markers/.test(document.body.textContent), null, { timeout: 20000 });
    const bad = await panel.call('no.such.command', {});
    check(!bad.ok && /no\.such\.command/.test(bad.error), 'an unknown command rejects with its message: ' + JSON.stringify(bad));
    check(panel.errors.length === 0, 'page errors: ' + panel.errors.join('; '));
  } finally {
    await panel.close();
    await server.stop();
  }
});

// The real fat-grafting panel against the real module. The walk through its four steps,
// cancelling a run and a bad volume depend on the module's commands and DOM; they live with
// the module in modules/fat-grafting/tests/panel/walkthrough.js:
//   module.exports = async ({ panel, server, check, headScan }) => { ... }
test('fat-grafting: the real panel loads and reaches its module', async () => {
  const lib = path.join(buildDir, 'bin/modules/libfat-grafting.so');
  const index = path.join(buildDir, 'bin/modules/fat-grafting/web/index.html');
  if (!fs.existsSync(lib) || !fs.existsSync(index)) throw new Skip('fat-grafting module or panel not built');
  const server = await startPanelServer(buildDir, Object.assign({ module: 'fat-grafting', model: headScan }, headScanLoad));
  const panel = await openPanel(server.url);
  try {
    const state = await panel.call('state', {});
    check(state.ok && typeof state.result.state === 'string', 'state: ' + JSON.stringify(state));
    const walk = path.join(sourceDir, 'modules/fat-grafting/tests/panel/walkthrough.js');
    if (fs.existsSync(walk)) await require(walk)({ panel, server, check, headScan });
    else console.log('  (no ' + path.relative(sourceDir, walk) + ' yet: the step walk is not run)');
    check(panel.errors.length === 0, 'page errors: ' + panel.errors.join('; '));
  } finally {
    await panel.close();
    await server.stop();
  }
});

// The compare module's panel, walked through by modules/compare/tests/panel/walkthrough.js.
test('compare: the real panel walks through its steps', async () => {
  const lib = path.join(buildDir, 'bin/modules/libcompare.so');
  const index = path.join(buildDir, 'bin/modules/compare/web/index.html');
  if (!fs.existsSync(lib) || !fs.existsSync(index)) throw new Skip('compare module or panel not built');
  const server = await startPanelServer(buildDir, { module: 'compare', model: phantom, units: 'mm' });
  const panel = await openPanel(server.url);
  try {
    await require(path.join(sourceDir, 'modules/compare/tests/panel/walkthrough.js'))({ panel, server, check });
    check(panel.errors.length === 0, 'page errors: ' + panel.errors.join('; '));
  } finally {
    await panel.close();
    await server.stop();
  }
});

// The physics scenes panel, walked through by modules/physics-scenarios/tests/panel/walkthrough.js.
test('physics-scenarios: the real panel walks through play, pause, step, reset', async () => {
  const lib = path.join(buildDir, 'bin/modules/libphysics-scenarios.so');
  const index = path.join(buildDir, 'bin/modules/physics-scenarios/web/index.html');
  if (!fs.existsSync(lib) || !fs.existsSync(index)) throw new Skip('physics-scenarios module or panel not built');
  const server = await startPanelServer(buildDir, { module: 'physics-scenarios' });
  const panel = await openPanel(server.url);
  try {
    await require(path.join(sourceDir, 'modules/physics-scenarios/tests/panel/walkthrough.js'))({ panel, server, check });
    check(panel.errors.length === 0, 'page errors: ' + panel.errors.join('; '));
  } finally {
    await panel.close();
    await server.stop();
  }
});

(async () => {
  let failed = 0;
  for (const t of tests) {
    try {
      await t.fn();
      console.log('PASS ' + t.name);
    } catch (e) {
      if (e instanceof Skip) { console.log('SKIP ' + t.name + ': ' + e.message); continue; }
      failed++;
      console.log('FAIL ' + t.name + '\n  ' + (e.stack || e));
    }
  }
  process.exit(failed ? 1 : 0);
})();
