// The panel of a module made by scripts/new-module.sh (modules/_template/, named scar-length),
// in headless Chromium over the desktop's panel server: it draws the module's state, computes,
// and shows a refused value. Usage: node template-panel.js BUILD_DIR MODULE_DIR
'use strict';
const { startPanelServer, openPanel, check } = require('./harness');

(async () => {
  const [buildDir, modulePath] = process.argv.slice(2);
  const server = await startPanelServer(buildDir, { module: 'scar-length', modulePath });
  const panel = await openPanel(server.url);
  try {
    const $value = (id) => panel.page.evaluate((i) => document.getElementById(i).value, id);
    await panel.page.waitForFunction(() => document.getElementById('scale').value === '2', null, { timeout: 20000 });
    await panel.page.evaluate(() => { document.getElementById('x').value = '4'; document.getElementById('compute').click(); });
    await panel.page.waitForFunction(() => document.getElementById('y').textContent === '8.00', null, { timeout: 20000 });
    check((await $value('x')) === '4', 'x kept');
    await panel.page.evaluate(() => {
      const s = document.getElementById('scale');
      s.value = '500';
      s.dispatchEvent(new Event('change'));
    });
    await panel.page.waitForFunction(() => /between 0 and 100/.test(document.getElementById('error').textContent), null, { timeout: 20000 });
    check(panel.errors.length === 0, 'page errors: ' + panel.errors.join('; '));
    console.log('template panel: state drawn, compute answered, 500 refused');
  } finally {
    await panel.close();
    await server.stop();
  }
})().catch((e) => { console.error(e); process.exit(1); });
