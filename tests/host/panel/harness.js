// Helpers for driving a module's real panel in headless Chromium against the real module:
// `planner --panel-server` serves the panel over HTTP and the bridge over a WebSocket.
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { chromium } = require('playwright-core');

const CHROMIUM = process.env.PLANNER_CHROMIUM || '/usr/bin/chromium';

// Starts the panel server; resolves {url, wsUrl, modelId, stop()} once it printed PANEL_URL.
function startPanelServer(buildDir, { module, model, units = 'dm', scale, modulePath } = {}) {
  const args = ['--panel-server'];
  if (module) args.push('--module', module);
  if (model) args.push('--model', model, '--units', units);
  if (scale) args.push('--scale', String(scale));
  const env = Object.assign({}, process.env);
  if (modulePath) env.PLANNER_MODULE_PATH = modulePath;
  const proc = spawn(path.join(buildDir, 'bin', 'planner'), args, { env, stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  proc.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    let out = '';
    const info = {};
    const timer = setTimeout(() => { proc.kill('SIGKILL'); reject(new Error('no PANEL_URL within 60 s\n' + stderr)); }, 60000);
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error('planner --panel-server exited ' + code + '\n' + stderr)); });
    proc.stdout.on('data', (d) => {
      out += d;
      for (const line of out.split('\n')) {
        if (line.startsWith('MODEL_ID ')) info.modelId = line.slice(9).trim();
        if (line.startsWith('WS_URL ')) info.wsUrl = line.slice(7).trim();
        if (line.startsWith('PANEL_URL ')) {
          clearTimeout(timer);
          proc.removeAllListeners('exit');
          info.url = line.slice(10).trim();
          info.stop = () => new Promise((done) => {
            if (proc.exitCode !== null) return done();
            proc.on('exit', () => done());
            proc.kill('SIGTERM');
          });
          resolve(info);
          return;
        }
      }
    });
  });
}

// Opens `url` in a fresh headless Chromium profile; resolves {page, errors, close()} once
// planner.ready resolved in the page.
async function openPanel(url) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'planner-panel-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(() => window.planner && window.planner.ready, null, { timeout: 20000 });
  await page.evaluate(() => window.planner.ready.then(() => true));
  return {
    page,
    errors,
    // planner.call inside the page (the panel's own bridge): resolves {ok, result | error}.
    call: (method, args) => page.evaluate(([m, a]) => window.planner.call(m, a).then(
      (result) => ({ ok: true, result }), (e) => ({ ok: false, error: e.message })), [method, args || {}]),
    close: async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
  };
}

function check(condition, message) {
  if (!condition) throw new Error('check failed: ' + message);
}

module.exports = { startPanelServer, openPanel, check };
