// The physics scenes panel in headless Chromium against the real module (planner --panel-server,
// the WebSocket bridge): the box shown on opening and stepped; the falling ball played, paused,
// reset, its speed changed; the cloths chosen; a bad speed refused. Loaded by tests/host/panel/run-panel-tests.js:
//   module.exports = async ({ panel, check }) => { ... }
'use strict';

module.exports = async ({ panel, check }) => {
  const page = panel.page;
  const text = async (selector) => (await page.textContent(selector)).trim();
  const waitFor = (fn, arg, timeout) => page.waitForFunction(fn, arg, { timeout: timeout || 30000 });
  const stepsShown = async () => parseInt(await text('#steps-text'), 10);

  // ---- opening the panel shows the particle box, paused at 0 s.
  await waitFor(() => document.getElementById('state-text').textContent === 'paused');
  check(await page.inputValue('#scene') === 'particle-box', 'the box is the first scene');
  check(/^8000 particles$/.test(await text('#count-text')), 'the box has 8000 particles: ' + await text('#count-text'));
  check(await text('#time-text') === '0.00 s', 'at 0 s: ' + await text('#time-text'));
  check(await page.isDisabled('#pause') && !(await page.isDisabled('#play')), 'paused: Play on, Pause off');

  // ---- Step: one time step of 1/60 s.
  await page.click('#step');
  await waitFor(() => /^1 /.test(document.getElementById('steps-text').textContent));
  check(await text('#time-text') === '0.02 s', 'one step is 1/60 s: ' + await text('#time-text'));

  // ---- The rest on the falling ball (a step of ~2 ms: the walk stays short on a loaded machine).
  await page.selectOption('#scene', 'falling-ball');
  await waitFor(() => /642 mesh vertices/.test(document.getElementById('count-text').textContent));
  check(/^0 /.test(await text('#steps-text')), 'a new scene starts at step 0');

  // ---- Play: the clock runs and the rates show.
  await page.click('#play');
  await waitFor(() => document.getElementById('state-text').textContent === 'playing');
  await waitFor(() => parseInt(document.getElementById('steps-text').textContent, 10) > 5, null, 60000);
  check(await page.isDisabled('#play') && !(await page.isDisabled('#pause')), 'playing: Pause on, Play off');
  await waitFor(() => parseFloat(document.getElementById('sps-text').textContent) > 0, null, 60000);

  // ---- Pause: the clock stops.
  await page.click('#pause');
  await waitFor(() => document.getElementById('state-text').textContent === 'paused');
  const paused = await stepsShown();
  await page.waitForTimeout(600);
  check(await stepsShown() === paused, 'no step while paused: ' + paused + ' then ' + await stepsShown());

  check(/last play/.test(await text('#sps-text')), 'paused after a play: its average: ' + await text('#sps-text'));

  // ---- Reset: back to 0 s.
  await page.click('#reset');
  await waitFor(() => /^0 /.test(document.getElementById('steps-text').textContent));
  check(await text('#time-text') === '0.00 s', 'reset to 0 s: ' + await text('#time-text'));

  // ---- The speed: dragged to 2x, kept by the module.
  await page.$eval('#speed', (el) => {
    el.value = '2';
    el.dispatchEvent(new Event('input'));
    el.dispatchEvent(new Event('change'));
  });
  await waitFor(() => document.getElementById('speed-text').textContent === '2.00×');
  const state = await panel.call('scene.state', {});
  check(state.ok && state.result.speed === 2, 'the module plays at 2x: ' + JSON.stringify(state.result && state.result.speed));

  // ---- Another scene: the cloths and their balls.
  await page.selectOption('#scene', 'cloths-and-balls');
  await waitFor(() => /4 particles, 2936 mesh vertices/.test(document.getElementById('count-text').textContent));
  check(/^0 /.test(await text('#steps-text')), 'a new scene starts at step 0');
  check(!/last play/.test(await text('#sps-text')), 'a new scene shows no earlier play: ' + await text('#sps-text'));

  // ---- A bad speed is refused with a readable message (the panel's own slider cannot send one).
  const bad = await panel.call('scene.speed', { factor: 'fast' });
  check(!bad.ok && /factor/.test(bad.error), 'a bad factor names the argument: ' + JSON.stringify(bad));
};
