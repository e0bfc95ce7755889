// Screenshot of the Rerun web viewer in Debian's headless Chromium (software rendering).
// usage: node shot.mjs URL OUT.png [WAIT_S]
import puppeteer from 'puppeteer-core';

const [url, out, waitS = '45'] = process.argv.slice(2);
// The window: tall enough that each of the eight time-series views labels its ticks.
const width = Number(process.env.WIDTH || 1600);
const height = Number(process.env.HEIGHT || 1400);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: [
    '--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
    `--window-size=${width},${height}`,
  ],
  defaultViewport: { width, height },
});
try {
  const page = await browser.newPage();
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  await new Promise((r) => setTimeout(r, Number(waitS) * 1000));
  await page.screenshot({ path: out });
} finally {
  await browser.close();
}
