// Loads a Coniectura report.html in headless Chromium and checks that it renders:
//   - no console errors (CSP violations included) and no uncaught script errors;
//   - no request leaves the machine (anything but file: and data: is blocked and reported);
//   - the contact sheet <img> has loaded (naturalWidth > 0), as has every other image,
//     and every image has alt text;
//   - the table script works: sorting the elements by frequency, filtering by text, the
//     certain elements collapsed at first and shown by their checkbox;
//   - every image is embedded (data: URIs) when --self-contained is given;
//   - the page reads at 1400 px and at 800 px: no horizontal scroll on the page, no
//     table wider than its column (a column scrolled off), no table cell taller than
//     three lines of its text (--layout-shots DIR saves a screenshot at each width);
//   - a screenshot of the first screen is not blank (enough pixels differ from the
//     background and enough colours appear).
// Prints a JSON summary on stdout. Exit status: 0 when every check passes, 1 when one
// fails, 2 on a usage error or when the browser cannot be started.
//
// Usage: node tools/node/report-check.mjs REPORT.html [--screenshot FILE.png]
//        [--full-page FILE.png] [--layout-shots DIR] [--self-contained] [--chromium PATH]
// The browser is Debian's chromium (/usr/bin/chromium, or $CHROMIUM, or --chromium).
import { writeFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchChromium, pageFailures, parseCheckArgs, pixelStats, watchPage } from './check-common.mjs';

const { report, options } = parseCheckArgs(
    'report-check',
    'node report-check.mjs REPORT.html [--screenshot FILE.png] [--full-page FILE.png] ' +
        '[--layout-shots DIR] [--self-contained] [--chromium PATH]',
    { '--screenshot': 'screenshot', '--full-page': 'fullPage', '--layout-shots': 'layoutShots' },
    { '--self-contained': 'selfContained' });

const result = {
    report: path.resolve(report),
    consoleErrors: [],
    consoleWarnings: [],
    pageErrors: [],
    blockedRequests: [],
    contactSheet: { present: false, loaded: false, naturalWidth: 0, naturalHeight: 0 },
    images: { total: 0, loaded: 0, withoutAlt: 0, notEmbedded: [] },
    layout: {},
    interactions: {},
    screenshot: {},
    failures: [],
};

const browser = await launchChromium('report-check', options.chromium, ['--disable-gpu']);

try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    // The report must load nothing from the network.
    await watchPage(page, result);

    await page.goto(pathToFileURL(path.resolve(report)).href, { waitUntil: 'load' });
    // Images decode asynchronously; wait until each has finished, loaded or not.
    await page.evaluate(() => Promise.all(Array.from(document.images).map((img) =>
        img.complete ? null : new Promise((done) => {
            img.addEventListener('load', done, { once: true });
            img.addEventListener('error', done, { once: true });
        }))));

    const images = await page.evaluate(() => {
        const all = Array.from(document.images);
        const sheet = document.querySelector('figure.contact-sheet img');
        return {
            total: all.length,
            loaded: all.filter((i) => i.complete && i.naturalWidth > 0).length,
            withoutAlt: all.filter((i) => !(i.getAttribute('alt') || '').trim()).length,
            notEmbedded: all.map((i) => i.getAttribute('src') || '')
                .filter((src) => !src.startsWith('data:')).slice(0, 20),
            sheet: sheet ? { present: true, loaded: sheet.complete && sheet.naturalWidth > 0,
                             naturalWidth: sheet.naturalWidth, naturalHeight: sheet.naturalHeight }
                         : { present: false, loaded: false, naturalWidth: 0, naturalHeight: 0 },
        };
    });
    result.contactSheet = images.sheet;
    result.images = { total: images.total, loaded: images.loaded, withoutAlt: images.withoutAlt,
                      notEmbedded: images.notEmbedded };

    // The first screen, before any interaction.
    const shot = await page.screenshot({ type: 'png' });
    if (options.screenshot) await writeFile(options.screenshot, shot);
    if (options.fullPage) await page.screenshot({ path: options.fullPage, fullPage: true });

    // The table script: sort, filter, hide certain rows.
    result.interactions = await page.evaluate(async () => {
        const out = {};
        const table = document.getElementById('elements-table');
        if (!table) return { elementsTable: false };
        out.elementsTable = true;
        const rows = () => Array.from(table.tBodies[0].rows);
        const visible = () => rows().filter((r) => !r.hidden);
        const th = Array.from(table.tHead.rows[0].cells)
            .find((c) => c.textContent.trim().startsWith('Frequency'));
        const button = th && th.querySelector('button');
        const freq = (r) => parseFloat(r.cells[th.cellIndex].getAttribute('data-v'));
        if (button) {
            button.click();
            const up = rows().map(freq);
            out.sortAscending = th.getAttribute('aria-sort') === 'ascending' &&
                up.every((v, i) => i === 0 || up[i - 1] <= v);
            button.click();
            const down = rows().map(freq);
            out.sortDescending = th.getAttribute('aria-sort') === 'descending' &&
                down.every((v, i) => i === 0 || down[i - 1] >= v);
        }
        const controls = document.querySelector('.controls[data-table="elements-table"]');
        out.controlsShown = !!controls && !controls.hidden;
        const search = controls && controls.querySelector('input[type="search"]');
        const output = controls && controls.querySelector('output');
        const wait = () => new Promise((done) => setTimeout(done, 300));
        if (search) {
            const before = visible().length;
            search.value = 'no element has this key \u2603';
            search.dispatchEvent(new Event('input', { bubbles: true }));
            await wait();
            out.filterHidesAll = visible().length === 0 &&
                !!output && output.textContent === 'showing 0 of ' + rows().length;
            search.value = '';
            search.dispatchEvent(new Event('input', { bubbles: true }));
            await wait();
            out.filterClearedShowsAll = visible().length === before;
        }
        const box = controls && controls.querySelector('input[type="checkbox"][data-hide="certain"]');
        if (box) {
            const onlyUncertain = () => visible().every((r) => !r.classList.contains('certain')) &&
                visible().length === rows().filter((r) => r.classList.contains('uncertain')).length;
            out.certainCollapsed = !box.checked && onlyUncertain();
            box.checked = true;
            box.dispatchEvent(new Event('change', { bubbles: true }));
            out.showCertain = visible().length === rows().length;
            box.checked = false;
            box.dispatchEvent(new Event('change', { bubbles: true }));
            out.hideCertain = onlyUncertain();
        }
        return out;
    });

    // The layout at two widths: the certain elements shown too, so every row is measured.
    await page.evaluate(() => {
        const box = document.querySelector('input[type="checkbox"][data-hide="certain"]');
        if (box && !box.checked) {
            box.checked = true;
            box.dispatchEvent(new Event('change', { bubbles: true }));
        }
    });
    for (const width of [1400, 800]) {
        await page.setViewportSize({ width, height: 900 });
        await page.waitForTimeout(100);
        result.layout[width] = await page.evaluate(() => {
            const doc = document.documentElement;
            const out = { pageScrollWidth: doc.scrollWidth, clientWidth: doc.clientWidth,
                          overflowingTables: [], tallCells: [], cellsMeasured: 0 };
            for (const wrap of document.querySelectorAll('.table-wrap, .attr')) {
                if (wrap.scrollWidth > wrap.clientWidth + 1) {
                    const t = wrap.querySelector('table');
                    out.overflowingTables.push(`${(t && t.id) || wrap.className}: ` +
                                               `${wrap.scrollWidth} > ${wrap.clientWidth}`);
                }
            }
            for (const table of document.querySelectorAll('table')) {
                const rows = Array.from(table.rows).filter((r) => !r.hidden).slice(0, 400);
                for (const row of rows) {
                    for (const cell of row.cells) {
                        const st = getComputedStyle(cell);
                        const line = parseFloat(st.lineHeight) ||
                                     1.45 * parseFloat(st.fontSize);
                        // The height of the cell's content (a row's cells all share its height).
                        const range = document.createRange();
                        range.selectNodeContents(cell);
                        const inner = range.getBoundingClientRect().height;
                        out.cellsMeasured++;
                        if (inner > 3 * line + 2 && out.tallCells.length < 20) {
                            out.tallCells.push(`${table.id || 'table'}: "${cell.textContent.trim()
                                .slice(0, 60)}" ${Math.round(inner)} px (line ${line} px)`);
                        }
                    }
                }
            }
            return out;
        });
        if (options.layoutShots) {
            await page.screenshot({ path: path.join(options.layoutShots, `layout-${width}.png`) });
        }
    }

    // Is the screenshot blank? Decode it in a blank page and count pixels that differ
    // from the most common colour, and the colours in use (quantised to 4 bits each).
    result.screenshot = await pixelStats(context, shot);
    if (options.screenshot) result.screenshot.path = path.resolve(options.screenshot);
} catch (e) {
    result.failures.push(`the check itself failed: ${e.message}`);
} finally {
    await browser.close();
}

const fail = (cond, message) => { if (cond) result.failures.push(message); };
result.failures.push(...pageFailures(result));
fail(!result.contactSheet.present, 'no contact sheet <img>');
fail(result.contactSheet.present && !result.contactSheet.loaded, 'the contact sheet did not load');
fail(result.images.loaded !== result.images.total, 'an image did not load');
fail(result.images.withoutAlt > 0, 'an image has no alt text');
fail(options.selfContained && result.images.notEmbedded.length > 0,
     'an image is not embedded: ' + result.images.notEmbedded.join(', '));
for (const [width, l] of Object.entries(result.layout)) {
    fail(l.pageScrollWidth > l.clientWidth + 1,
         `the page scrolls horizontally at ${width} px (${l.pageScrollWidth} > ${l.clientWidth})`);
    fail(l.overflowingTables.length > 0,
         `a table is wider than its column at ${width} px: ${l.overflowingTables.join('; ')}`);
    fail(l.tallCells.length > 0,
         `table cells taller than three lines at ${width} px: ${l.tallCells.join('; ')}`);
}
for (const k of ['elementsTable', 'sortAscending', 'sortDescending', 'controlsShown',
                 'filterHidesAll', 'filterClearedShowsAll', 'certainCollapsed', 'showCertain',
                 'hideCertain']) {
    fail(result.interactions[k] !== true, `interaction check ${k}`);
}
fail(!(result.screenshot.foregroundFraction > 0.02 && result.screenshot.colours >= 8),
     'the screenshot is blank');
result.ok = result.failures.length === 0;
console.log(JSON.stringify(result, null, 2));
process.exit(result.ok ? 0 : 1);
