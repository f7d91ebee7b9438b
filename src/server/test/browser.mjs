// Drives headless Chromium over the DevTools protocol (--remote-debugging-pipe) for the dashboard's
// browser tests: opens URL, waits until WAIT (a JavaScript expression) is true, evaluates EVAL
// (its value, awaited, is printed as JSON) and takes a screenshot of the page.
//   node browser.mjs URL WAIT EVAL [SCREENSHOT.png] [TIMEOUT_MS]   (@FILE: an argument's text)
// Prints {"result": ..., "waited_ms": ...}; exit 1 with a line on stderr on a timeout or a
// script error.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const arg = a => (a && a.startsWith('@') ? readFileSync(a.slice(1), 'utf8') : a);
const [url, wait, evaluate, screenshot, timeoutText] = process.argv.slice(2).map(arg);
const timeout = Number(timeoutText || 60000);
const profile = mkdtempSync(join(tmpdir(), 'cogil_chromium_'));
const chromium = spawn('chromium', [
  '--headless', '--no-sandbox', '--remote-debugging-pipe', '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader', '--no-first-run', '--disable-extensions',
  `--user-data-dir=${profile}`, 'about:blank'], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
const [toChrome, fromChrome] = [chromium.stdio[3], chromium.stdio[4]];

let nextId = 1, buffer = '';
const pending = new Map();
fromChrome.on('data', chunk => {
  buffer += chunk.toString('utf8');
  for (let end; (end = buffer.indexOf('\0')) >= 0;) {
    const message = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    const waiting = pending.get(message.id);
    if (!waiting) continue;
    pending.delete(message.id);
    if (message.error) waiting.reject(new Error(JSON.stringify(message.error)));
    else waiting.resolve(message.result);
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  toChrome.write(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }) + '\0');
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject }));
}
function finish(code, line) {
  if (line) process.stderr.write(line + '\n');
  const done = () => {
    try { rmSync(profile, { recursive: true, force: true }); } catch { /* Chromium's late writes */ }
    process.exit(code);
  };
  chromium.on('exit', done);
  send('Browser.close').catch(() => {});
  setTimeout(() => { chromium.kill(); setTimeout(done, 500); }, 3000);
}
const deadline = setTimeout(() => finish(1, `browser.mjs: timed out after ${timeout} ms`), timeout);

async function value(session, expression) {
  const r = await send('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true }, session);
  if (r.exceptionDetails) throw new Error(r.exceptionDetails.exception?.description || r.exceptionDetails.text);
  return r.result.value;
}

try {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  await send('Emulation.setDeviceMetricsOverride',
             { width: 1400, height: 1900, deviceScaleFactor: 1, mobile: false }, sessionId);
  const start = Date.now();
  await send('Page.navigate', { url }, sessionId);
  while (!(await value(sessionId, `Boolean(${wait})`).catch(() => false)))
    await new Promise(r => setTimeout(r, 50));
  const waited = Date.now() - start;
  const result = await value(sessionId, evaluate);
  await value(sessionId, 'new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))');
  if (screenshot) {
    const { data } = await send('Page.captureScreenshot', { format: 'png' }, sessionId);
    writeFileSync(screenshot, Buffer.from(data, 'base64'));
  }
  process.stdout.write(JSON.stringify({ result, waited_ms: waited }) + '\n');
  clearTimeout(deadline);
  finish(0);
} catch (e) {
  clearTimeout(deadline);
  finish(1, 'browser.mjs: ' + e.message);
}
