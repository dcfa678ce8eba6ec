// What the headless-Chromium checks of Coniectura's reports (report-check.mjs,
// browser-check.mjs) share: their command line, starting Chromium, watching a
// page for console errors, script errors and requests that leave the machine,
// and pixel statistics of a screenshot.
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';

// Parses `REPORT.html [--flag VALUE]… [--switch]…`: `values` maps each flag
// taking a value to its option name, `switches` each flag without one. Exits
// with status 2 and `usageLine` on a usage error.
export function parseCheckArgs(tool, usageLine, values, switches = {}) {
    const usage = (message) => {
        if (message) console.error(`${tool}: ${message}`);
        console.error(`usage: ${usageLine}`);
        process.exit(2);
    };
    const options = { chromium: process.env.CHROMIUM || '/usr/bin/chromium' };
    for (const name of Object.values(values)) options[name] ??= '';
    for (const name of Object.values(switches)) options[name] = false;
    const flags = { '--chromium': 'chromium', ...values };
    const args = process.argv.slice(2);
    let report = '';
    for (let i = 0; i < args.length; i++) {
        const a = args[i];
        if (flags[a]) options[flags[a]] = args[++i] ?? usage(`${a} needs a value`);
        else if (switches[a]) options[switches[a]] = true;
        else if (a.startsWith('--')) usage(`unknown option ${a}`);
        else if (!report) report = a;
        else usage('one report at a time');
    }
    if (!report) usage('no report given');
    if (!existsSync(report)) usage(`cannot read '${report}'`);
    if (!existsSync(options.chromium)) usage(`no browser at '${options.chromium}'`);
    return { report, options };
}

// Headless Chromium with no network chatter, `extraArgs` added; exits with
// status 2 when it cannot start.
export async function launchChromium(tool, executablePath, extraArgs) {
    try {
        return await chromium.launch({
            executablePath,
            args: ['--headless', '--no-sandbox', ...extraArgs, '--disable-background-networking',
                   '--no-first-run', '--disable-component-update', '--disable-sync'],
        });
    } catch (e) {
        console.error(`${tool}: cannot start ${executablePath}: ${e.message}`);
        process.exit(2);
    }
}

// Records the page's console errors (and warnings, when `result` has a
// consoleWarnings list), uncaught script errors, and every request outside
// file: and data:, which is blocked.
export async function watchPage(page, result) {
    page.on('console', (msg) => {
        const text = `${msg.text()} (${msg.location().url || 'page'}:${msg.location().lineNumber})`;
        if (msg.type() === 'error') result.consoleErrors.push(text);
        else if (msg.type() === 'warning' && result.consoleWarnings) result.consoleWarnings.push(text);
    });
    page.on('pageerror', (e) => result.pageErrors.push(String(e && e.stack || e)));
    await page.route('**/*', (route) => {
        const url = route.request().url();
        if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
        result.blockedRequests.push(url);
        return route.abort();
    });
}

// Pixel statistics of a PNG, decoded in a blank page of `context`: its size,
// the colours in use and the share of pixels that differ from the most common
// colour (quantised to 4 bits a channel); with `other`, also the share of
// pixels that differ between the two.
export async function pixelStats(context, png, other) {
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
            return { width: c.width, height: c.height,
                     data: g.getImageData(0, 0, c.width, c.height).data };
        };
        const image = await decode(a);
        const px = image.data;
        const counts = new Map();
        for (let i = 0; i < px.length; i += 4) {
            const key = (px[i] >> 4) << 8 | (px[i + 1] >> 4) << 4 | (px[i + 2] >> 4);
            counts.set(key, (counts.get(key) || 0) + 1);
        }
        const total = px.length / 4;
        const out = { width: image.width, height: image.height, colours: counts.size,
                      foregroundFraction: (total - Math.max(...counts.values())) / total };
        if (b) {
            const qx = (await decode(b)).data;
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

// The failures every check records from watchPage: console errors, uncaught
// script errors and requests outside file: and data:.
export function pageFailures(result) {
    const out = [];
    if (result.consoleErrors.length > 0) out.push('console errors');
    if (result.pageErrors.length > 0) out.push('uncaught script errors');
    if (result.blockedRequests.length > 0) out.push('requests outside file: and data:');
    return out;
}
