// The compare panel in headless Chromium against the real module (planner --panel-server, the
// WebSocket bridge): the four steps by clicking and typing, the phantom against its own mirror
// image (the phantom is symmetric: no deficit), a second model loaded through the host, a bad
// parameter shown as a readable error, the legend, histogram and report with their units, an
// export. Loaded by tests/host/panel/run-panel-tests.js:
//   module.exports = async ({ panel, server, check }) => { ... }
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');

const sourceDir = path.resolve(__dirname, '../../../..');

module.exports = async ({ panel, server, check }) => {
  const page = panel.page;
  const markerFile = path.join(sourceDir, 'resources/models/phantom-left-cheek.mrk.json');
  const text = (selector) => page.textContent(selector);
  const visible = (selector) => page.isVisible(selector);
  const waitFor = (fn, arg, timeout) => page.waitForFunction(fn, arg, { timeout: timeout || 30000 });
  const pageShown = (n) => waitFor((k) => !document.getElementById('page-' + k).hidden &&
    document.getElementById('step-' + k).className === 'current', n);
  const errorText = async () => ((await visible('#error')) ? (await text('#error')).trim() : '');
  const idle = () => waitFor(() => document.getElementById('busy').hidden, null, 60000);
  const reportRow = async (label) => {
    const rows = await page.$$eval('#report tr', (trs) => trs.map((tr) => tr.textContent));
    return rows.find((r) => r.indexOf(label) === 0) || '';
  };

  // ---- step 1: A is the store's model; B left empty (mirror A).
  await pageShown(1);
  await waitFor((id) => Array.from(document.querySelectorAll('#model-a option')).some((o) => o.value === id), server.modelId);
  await page.selectOption('#model-a', server.modelId);
  await page.selectOption('#model-b', '');
  await page.click('#select');

  // ---- step 2: the outline from the marker file.
  await pageShown(2);
  await page.fill('#markers-path', markerFile);
  await page.click('#markers-load');
  await waitFor(() => document.querySelectorAll('#outline li').length === 8);
  check(/\(-?\d+\.\d, -?\d+\.\d, -?\d+\.\d\) mm/.test(await text('#outline li')), 'a marker shows its position in mm');
  await page.click('#to-compare');

  // ---- step 3: a bad keep fraction is refused with its name; then mirror and run.
  await pageShown(3);
  // The form is the module's parameter table (params.table): a field for each, with its range.
  const table = await panel.call('params.table', {});
  check(table.ok, 'params.table: ' + JSON.stringify(table).slice(0, 200));
  for (const p of table.result.parameters) check(await page.$('#' + p.key.replace(/_/g, '-')) !== null, 'a field for ' + p.key);
  check(await page.getAttribute('#keep-fraction', 'max') === '1', 'keep_fraction has the table\'s max');
  check((await text('label:has(#range-mm)')).indexOf('mm') >= 0, 'a made field is labelled with its unit');
  await page.fill('#keep-fraction', '5');
  await page.click('#run');
  await waitFor(() => !document.getElementById('error').hidden);
  check(/keep_fraction/.test(await errorText()), 'the refusal names the parameter: ' + await errorText());
  await page.fill('#keep-fraction', '0.9');
  await page.check('#mirror');
  await page.click('#run');
  await idle();

  // ---- step 4: the numbers, the legend and the histogram.
  await pageShown(4);
  check(await errorText() === '', 'no error after the run: ' + await errorText());
  const deficit = await reportRow('Deficit against the mirrored side');
  const cm3 = parseFloat(deficit.replace(/^[^0-9-]*/, ''));
  check(/cm³$/.test(deficit) && Math.abs(cm3) < 0.2, 'the symmetric phantom shows no deficit: ' + deficit);
  check(/mm$/.test(await text('#legend-high')), 'the legend is in mm: ' + await text('#legend-high'));
  check((await page.$$('#histogram div')).length === 40, 'the histogram has its 40 bins');
  check(/ mm$/.test(await reportRow('Hausdorff')), 'the Hausdorff distance is in mm');

  // ---- export into a fresh folder.
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'compare-panel-')) + '/export';
  await page.fill('#export-dir', out);
  await page.click('#export');
  await waitFor(() => /Written to/.test(document.getElementById('export-status').textContent));
  check(fs.existsSync(path.join(out, 'compared.ply')) && fs.existsSync(path.join(out, 'report.json')), 'the export is written');
  fs.rmSync(path.dirname(out), { recursive: true, force: true });

  // ---- the mirror plane from landmark pairs: the cheek markers (one side) and their mirror
  // images across x = 0 (the phantom's plane) as partners; the plane found is that one.
  const pairs = fs.mkdtempSync(path.join(os.tmpdir(), 'compare-pairs-'));
  const oneSide = JSON.parse(fs.readFileSync(markerFile, 'utf8'));
  const otherSide = JSON.parse(JSON.stringify(oneSide));
  otherSide.markups[0].controlPoints.forEach((p) => { p.position[0] = -p.position[0]; });
  fs.writeFileSync(path.join(pairs, 'one.mrk.json'), JSON.stringify(oneSide));
  fs.writeFileSync(path.join(pairs, 'other.mrk.json'), JSON.stringify(otherSide));
  await page.click('#step-2');
  await pageShown(2);
  await page.fill('#landmarks-a-path', path.join(pairs, 'one.mrk.json'));
  await page.click('#landmarks-a-load');
  await page.fill('#landmarks-b-path', path.join(pairs, 'other.mrk.json'));
  await page.click('#landmarks-b-load');
  await waitFor(() => /8 mirror landmarks on one side, 8 partners/.test(document.getElementById('landmark-count').textContent) ||
                      /8 landmarks on A, 8 on B/.test(document.getElementById('landmark-count').textContent));
  await page.click('#to-compare');
  await pageShown(3);
  check(!(await page.isDisabled('#mirror-plane')), 'the mirror plane choice is open while mirroring');
  await page.selectOption('#mirror-plane', 'landmarks');
  await page.click('#run');
  await idle();
  await pageShown(4);
  check(await errorText() === '', 'no error after the landmark mirror: ' + await errorText());
  check(/from 8 landmark pairs, 0\.00 mm RMS/.test(await reportRow('Mirror plane')), 'the plane from the pairs: ' + await reportRow('Mirror plane'));
  const deficitPairs = await reportRow('Deficit against the mirrored side');
  check(Math.abs(parseFloat(deficitPairs.replace(/^[^0-9-]*/, ''))) < 0.2, 'the symmetric phantom, landmark plane: no deficit: ' + deficitPairs);
  fs.rmSync(pairs, { recursive: true, force: true });
  await page.click('#step-3');
  await pageShown(3);
  await page.selectOption('#mirror-plane', 'automatic');

  // ---- a second model (the phantom again) through the host, compared with A: nothing between.
  const loaded = await panel.call('host.load_model', { path: path.join(sourceDir, 'resources/models/phantom-head.ply'), units: 'mm' });
  check(loaded.ok, 'host.load_model: ' + JSON.stringify(loaded));
  await page.click('#step-1');
  await pageShown(1);
  await waitFor((id) => Array.from(document.querySelectorAll('#model-b option')).some((o) => o.value === id), loaded.result.id);
  await page.selectOption('#model-b', loaded.result.id);
  await page.click('#select');
  await pageShown(2);
  await page.click('#to-compare');
  await pageShown(3);
  await page.uncheck('#mirror');
  await page.click('#run');
  await idle();
  await pageShown(4);
  const between = await reportRow('Volume between, inside the outline');
  check(Math.abs(parseFloat(between.replace(/^[^0-9-]*/, ''))) < 0.01, 'a model against its copy: nothing between: ' + between);
  check(/0\.00\d mm RMS/.test(await reportRow('Alignment (ICP)')), 'the copy aligns exactly: ' + await reportRow('Alignment (ICP)'));
};
