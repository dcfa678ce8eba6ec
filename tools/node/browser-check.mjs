// Checks the hypothesis browser of a Coniectura report.html in headless
// Chromium, with WebGL through SwiftShader (no GPU needed):
//   - no console errors and no uncaught script errors; nothing but file: and
//     data: is requested (anything else is blocked and reported);
//   - the browser starts (window.coniecturaBrowser) and its canvas is not
//     blank (enough pixels differ from the background, enough colours);
//   - "next" shows another hypothesis and changes the picture;
//   - clicking an element in view shows its key in the info panel;
//   - colouring by element frequency changes the picture;
//   - filtering by an attr keeps fewer hypotheses, and "none" all again.
// Prints a JSON summary on stdout. Exit status: 0 when every check passes, 1
// when one fails, 2 on a usage error or when the browser cannot be started.
//
// Usage: node tools/node/browser-check.mjs REPORT.html [--screenshot FILE.png]
//        [--chromium PATH]
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

function usage(message) {
    if (message) console.error(`browser-check: ${message}`);
    console.error('usage: node browser-check.mjs REPORT.html [--screenshot FILE.png] [--chromium PATH]');
    process.exit(2);
}

const args = process.argv.slice(2);
const options = { screenshot: '', chromium: process.env.CHROMIUM || '/usr/bin/chromium' };
let report = '';
for (let i = 0; i < args.length; i++) {
    const a = args[i];
    if (a === '--screenshot') options.screenshot = args[++i] ?? usage('--screenshot needs a file');
    else if (a === '--chromium') options.chromium = args[++i] ?? usage('--chromium needs a path');
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else if (!report) report = a;
    else usage('one report at a time');
}
if (!report) usage('no report given');
if (!existsSync(report)) usage(`cannot read '${report}'`);
if (!existsSync(options.chromium)) usage(`no browser at '${options.chromium}'`);

const result = {
    report: path.resolve(report),
    consoleErrors: [],
    pageErrors: [],
    blockedRequests: [],
    started: false,
    canvas: {},
    next: {},
    click: {},
    frequency: {},
    filter: {},
    failures: [],
};

let browser;
try {
    browser = await chromium.launch({
        executablePath: options.chromium,
        args: ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
               '--disable-background-networking', '--no-first-run', '--disable-component-update',
               '--disable-sync'],
    });
} catch (e) {
    console.error(`browser-check: cannot start ${options.chromium}: ${e.message}`);
    process.exit(2);
}

// Pixel statistics of a PNG, and the share of pixels that differ from another
// (quantised to 4 bits a channel), decoded in a blank page.
async function pixels(context, png, other) {
    const probe = await context.newPage();
    const stats = await probe.evaluate(async ([a, b]) => {
        const decode = async (url) => {
            const img = new Image();
            img.src = url;
            await img.decode();
            const c = document.createElement('canvas');
            c.width = img.naturalWidth;
            c.height = img.naturalHeight;
            const g = c.getContext('2d');
            g.drawImage(img, 0, 0);
            return g.getImageData(0, 0, c.width, c.height).data;
        };
        const px = await decode(a);
        const counts = new Map();
        for (let i = 0; i < px.length; i += 4) {
            const key = (px[i] >> 4) << 8 | (px[i + 1] >> 4) << 4 | (px[i + 2] >> 4);
            counts.set(key, (counts.get(key) || 0) + 1);
        }
        const total = px.length / 4;
        const out = { colours: counts.size,
                      foregroundFraction: (total - Math.max(...counts.values())) / total };
        if (b) {
            const qx = await decode(b);
            let differ = 0;
            for (let i = 0; i < px.length; i += 4) {
                if ((px[i] >> 4) !== (qx[i] >> 4) || (px[i + 1] >> 4) !== (qx[i + 1] >> 4) ||
                    (px[i + 2] >> 4) !== (qx[i + 2] >> 4)) differ++;
            }
            out.differingFraction = qx.length === px.length ? differ / total : 1;
        }
        return out;
    }, ['data:image/png;base64,' + png.toString('base64'),
        other ? 'data:image/png;base64,' + other.toString('base64') : '']);
    await probe.close();
    return stats;
}

try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    page.on('console', (msg) => {
        if (msg.type() === 'error') {
            result.consoleErrors.push(`${msg.text()} (${msg.location().url || 'page'}:${msg.location().lineNumber})`);
        }
    });
    page.on('pageerror', (e) => result.pageErrors.push(String(e && e.stack || e)));
    await page.route('**/*', (route) => {
        const url = route.request().url();
        if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
        result.blockedRequests.push(url);
        return route.abort();
    });
    await page.goto(pathToFileURL(path.resolve(report)).href, { waitUntil: 'load' });
    // Started, or gave up saying why (a note in place of the canvas).
    await page.waitForFunction(() => window.coniecturaBrowser ||
                                     document.querySelector('#hb .missing, #browser .missing'),
                               null, { timeout: 10000 }).catch(() => null);
    result.started = await page.evaluate(() => !!window.coniecturaBrowser);
    if (!result.started) throw new Error('the browser did not start (no window.coniecturaBrowser)');
    const canvas = page.locator('#hb canvas');
    await canvas.scrollIntoViewIfNeeded();
    const state = () => page.evaluate(() => window.coniecturaBrowser.state());
    const shot = () => canvas.screenshot({ type: 'png' });

    const first = await shot();
    if (options.screenshot) await writeFile(options.screenshot, first);
    result.canvas = { ...(await pixels(context, first)), state: await state() };

    // Next: another hypothesis, another picture.
    const before = await state();
    await page.click('#hb [data-hb="next"]');
    const after = await state();
    const second = await shot();
    result.next = { before: before.sample, after: after.sample, at: after.at,
                    differingFraction: (await pixels(context, second, first)).differingFraction };

    // A click on an element in view shows its key.
    const point = await page.evaluate(() => window.coniecturaBrowser.clickablePoint());
    if (point) {
        await page.mouse.click(point.x, point.y);
        const shown = await page.locator('#hb [data-hb="key"]').textContent({ timeout: 2000 })
            .catch(() => '');
        result.click = { expected: point.key, shown, selected: (await state()).selected };
    } else {
        result.click = { expected: null, shown: '' };
    }

    // Colour by element frequency: another picture.
    const labelShot = await shot();
    await page.selectOption('#hb [data-hb="colour"]', 'frequency');
    result.frequency.differingFraction =
        (await pixels(context, await shot(), labelShot)).differingFraction;

    // Filter by the first attr that varies, its first value: fewer hypotheses.
    const columns = (await state()).columns;
    if (columns.length) {
        await page.selectOption('#hb [data-hb="filter-attr"]', columns[0]);
        const filtered = await state();
        await page.selectOption('#hb [data-hb="filter-attr"]', '');
        const cleared = await state();
        result.filter = { attr: columns[0], total: filtered.total, shown: filtered.shown,
                          cleared: cleared.shown,
                          count: await page.locator('#hb [data-hb="filter-count"]').textContent() };
    }
} catch (e) {
    result.failures.push(`the check itself failed: ${e.message}`);
} finally {
    await browser.close();
}

const fail = (cond, message) => { if (cond) result.failures.push(message); };
fail(result.consoleErrors.length > 0, 'console errors');
fail(result.pageErrors.length > 0, 'uncaught script errors');
fail(result.blockedRequests.length > 0, 'requests outside file: and data:');
fail(!(result.canvas.foregroundFraction > 0.02 && result.canvas.colours >= 8), 'the canvas is blank');
fail(!(result.next.after !== result.next.before && result.next.differingFraction > 0.005),
     '"next" did not change the hypothesis and its picture');
fail(!(result.click.expected && result.click.shown === result.click.expected),
     'clicking an element did not show its key');
fail(!(result.frequency.differingFraction > 0.005), 'colouring by frequency changed nothing');
fail(result.filter.attr !== undefined &&
     !(result.filter.shown >= 1 && result.filter.shown < result.filter.total &&
       result.filter.cleared === result.filter.total), 'the attr filter');
result.ok = result.failures.length === 0;
console.log(JSON.stringify(result, null, 2));
process.exit(result.ok ? 0 : 1);
