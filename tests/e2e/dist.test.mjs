// Browser and build tests of the package for authors, on one path:
// `node dist.test.mjs WORK webgpu|webgl SHOTS`. Run by `cargo xtask test`, which first makes, in
// WORK, the package (stereoflight-VERSION/ and its .tgz, from the dev build), the mdBook and
// Sphinx examples built with the package copied into them (book/, sphinx/), and the typed
// example with the tarball installed by npm (typed/).
//
// The mdBook chapter and the Sphinx page draw; the declarations cover every export, method, attribute and event,
// and nothing more; `tsc --noEmit` passes on the typed example (and its marked mistakes are
// errors); every hash in integrity.json is right and a changed .wasm is refused; a page opened
// as a file, a .wasm with the wrong MIME type or none at all each say what to change.
import crypto from 'node:crypto';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import ts from 'typescript';
import { launch, openPage, pixelStats, suite, assert, until } from './lib.mjs';

const { base: work, variant, shots, check, finish } = suite('dist.test.mjs', 'dist ');

const packageDir = fs.readdirSync(work).map((f) => path.join(work, f))
  .find((f) => path.basename(f).startsWith('stereoflight-') && fs.statSync(f).isDirectory());
assert(packageDir, `no stereoflight-VERSION folder in ${work}`);
const packageName = path.basename(packageDir);

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.css': 'text/css', '.svg': 'image/svg+xml', '.wasm': 'application/wasm', '.json': 'application/json',
  '.png': 'image/png', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf',
};

/// A server of WORK with four faces: /ok/ as it should be, /wrong-mime/ with .wasm as
/// text/plain, /no-wasm/ without the .wasm (404), /tampered/ with one byte of the .wasm changed.
const server = http.createServer((request, response) => {
  const url = new URL(request.url, 'http://x');
  // Chromium asks a page without an icon for the site's; there is none, and that is no error.
  if (url.pathname === '/favicon.ico') {
    response.writeHead(204);
    response.end();
    return;
  }
  const [, mode, ...rest] = url.pathname.split('/');
  const file = path.join(work, ...rest.map(decodeURIComponent));
  if (!file.startsWith(work) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    response.writeHead(404, { 'Content-Type': 'text/plain' });
    response.end('not found');
    return;
  }
  const ext = path.extname(file);
  let type = TYPES[ext] ?? 'application/octet-stream';
  let body = fs.readFileSync(file);
  if (ext === '.wasm') {
    if (mode === 'wrong-mime') type = 'text/plain';
    if (mode === 'no-wasm') {
      response.writeHead(404, { 'Content-Type': 'text/html' });
      response.end('<h1>Not Found</h1>');
      return;
    }
    if (mode === 'tampered') {
      body = Buffer.from(body);
      body[body.length - 1] ^= 1;
    }
  }
  response.writeHead(200, { 'Content-Type': type, 'Content-Length': body.length });
  response.end(body);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const drawing = (selector) => {
  const el = document.querySelector(selector);
  return el && el.instance && el.instance.isLive && el.instance.backend !== '';
};

async function elementStats(page, selector, name) {
  await page.evaluate((s) => document.querySelector(s).scrollIntoView({ block: 'center' }), selector);
  await page.waitForTimeout(1500);
  const box = await page.locator(selector).boundingBox();
  const buffer = await page.screenshot({ path: `${shots}/${variant}-${name}.png` });
  const viewport = page.viewportSize();
  const rect = { x: box.x, y: Math.max(0, box.y), w: Math.min(box.width, viewport.width), h: Math.min(box.height, viewport.height - Math.max(0, box.y)) };
  return pixelStats(buffer, rect);
}

/// The text an element shows: its shadow root's (the instance, or its message), else its own.
const shown = (selector) => {
  const el = document.querySelector(selector);
  return el.shadowRoot ? el.shadowRoot.textContent : el.textContent;
};

const browser = await launch(variant);
try {
  await check('the mdBook chapter, built with the package copied into the book, draws its instances, and axe-core finds no A/AA violation in them', async () => {
    const page = await openPage(browser, `${origin}/ok/book/attitude.html`);
    await until(page, drawing, '#hammerhead', 'the chapter\'s hammerhead to draw');
    const stats = await elementStats(page, '#hammerhead', 'mdbook-hammerhead');
    assert(stats.variance > 100 && stats.colours > 30, `the chapter's instance looks blank: ${JSON.stringify(stats)}`);
    await until(page, drawing, '#lesson', 'the chapter\'s lesson to draw');
    const lesson = await page.evaluate(() => document.getElementById('lesson').instance.goals());
    assert(lesson && lesson.title === 'Why the vertical breaks Euler angles', JSON.stringify(lesson));
    // The instances in someone else's page (mdBook's theme): axe-core finds no WCAG 2.1 A/AA
    // violation in them.
    await page.evaluate(fs.readFileSync(new URL('./node_modules/axe-core/axe.min.js', import.meta.url), 'utf8'));
    const result = await page.evaluate(() => window.axe.run({ include: [['stereo-flight']] }, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    }));
    const violations = result.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
    assert(violations.length === 0, `axe-core in the book: ${violations.join(' | ')}`);
    assert(result.passes.length > 5, `axe-core checked ${result.passes.length} rules only`);
    const title = await page.title();
    assert(title.includes('Attitude through the vertical'), `mdBook's page title: ${title}`);
    assert(page.errors.length === 0, page.errors.join('\n'));
    await page.context().close();
  });

  await check('the Sphinx page, built with the package in _static/, draws its instance', async () => {
    const page = await openPage(browser, `${origin}/ok/sphinx/attitude.html`);
    await until(page, drawing, 'stereo-flight', 'the Sphinx page\'s instance to draw');
    const stats = await elementStats(page, 'stereo-flight', 'sphinx-hammerhead');
    assert(stats.variance > 100 && stats.colours > 30, `the Sphinx page's instance looks blank: ${JSON.stringify(stats)}`);
    assert(page.errors.length === 0, page.errors.join('\n'));
    await page.context().close();
  });

  await check('a page opened as a file shows what to do instead (serve it over http)', async () => {
    const page = await openPage(browser, `file://${packageDir}/examples/plain.html`);
    await page.waitForTimeout(1500);
    const text = await page.evaluate(shown, '#hammerhead');
    assert(/served over http|file:\/\//.test(text) && text.includes('http.server'), `a file:// page shows: ${text}`);
    await page.screenshot({ path: `${shots}/${variant}-dist-file-url.png` });
    // The iframe's page and the whole app say it too.
    for (const [file, selector] of [['embed.html', '#instance'], ['index.html', '#status']]) {
      await page.goto(`file://${packageDir}/${file}`);
      await page.waitForTimeout(1000);
      const said = await page.evaluate(shown, selector);
      assert(said.includes('served over http'), `${file} from a file shows: ${said}`);
    }
    await page.context().close();
  });

  await check('a .wasm served with the wrong MIME type still runs, and the instance says to serve application/wasm', async () => {
    const page = await openPage(browser, `${origin}/wrong-mime/${packageName}/examples/plain.html`);
    await until(page, drawing, '#hammerhead', 'the instance to draw');
    const notice = await page.evaluate(() =>
      document.getElementById('hammerhead').shadowRoot.querySelector('.notice')?.textContent ?? '');
    assert(notice.includes("'text/plain', not 'application/wasm'") && notice.includes('AddType application/wasm .wasm'),
      `notice: ${notice}`);
    const stats = await elementStats(page, '#hammerhead', 'dist-wrong-mime');
    assert(stats.variance > 100, `blank: ${JSON.stringify(stats)}`);
    await page.context().close();
  });

  await check('a missing .wasm, and a changed one, are named in the element', async () => {
    const missing = await openPage(browser, `${origin}/no-wasm/${packageName}/examples/plain.html`);
    const said = await until(missing, () => {
      const el = document.getElementById('hammerhead');
      return el.shadowRoot?.querySelector('.failed')?.textContent;
    }, null, 'the message');
    assert(said.includes('answered HTTP 404') && said.includes('pkg/'), `missing: ${said}`);
    await missing.context().close();
    const tampered = await openPage(browser, `${origin}/tampered/${packageName}/examples/plain.html`);
    const refused = await until(tampered, () => {
      const el = document.getElementById('hammerhead');
      return el.shadowRoot?.querySelector('.failed')?.textContent;
    }, null, 'the message');
    assert(refused.includes('fails its integrity check') && refused.includes('Copy the whole package again'), `tampered: ${refused}`);
    await tampered.screenshot({ path: `${shots}/${variant}-dist-tampered.png` });
    await tampered.context().close();
  });

  if (variant === 'webgpu') {
    await check('integrity.json: every file\'s SHA-384 is right; stereoflight.js fetches the .wasm with its hash; the README\'s snippet draws with its hash and is refused with another', async () => {
      const { algorithm, files } = JSON.parse(fs.readFileSync(path.join(packageDir, 'integrity.json'), 'utf8'));
      assert(algorithm === 'sha384', algorithm);
      const listed = Object.keys(files).sort();
      const present = [];
      const walk = (dir) => {
        for (const f of fs.readdirSync(dir)) {
          const full = path.join(dir, f);
          if (fs.statSync(full).isDirectory()) walk(full);
          else present.push(path.relative(packageDir, full).split(path.sep).join('/'));
        }
      };
      walk(packageDir);
      const expected = present.filter((f) => f !== 'integrity.json').sort();
      assert(JSON.stringify(listed) === JSON.stringify(expected), `listed ${listed} but the package has ${expected}`);
      for (const [file, hash] of Object.entries(files)) {
        const actual = `sha384-${crypto.createHash('sha384').update(fs.readFileSync(path.join(packageDir, file))).digest('base64')}`;
        assert(actual === hash, `${file}: integrity.json says ${hash}, the file is ${actual}`);
      }
      const module = fs.readFileSync(path.join(packageDir, 'stereoflight/loader.js'), 'utf8');
      assert(module.includes(`const WASM_INTEGRITY = '${files['pkg/stereoflight_bg.wasm']}';`), 'the loader lacks the .wasm hash');
      const readme = fs.readFileSync(path.join(packageDir, 'README.md'), 'utf8');
      assert(readme.includes(files['stereoflight.js']) && !readme.includes('{{'), 'the README\'s hashes');
      // The README's first snippet, as an author copies it (the package at /stereoflight/ on
      // their site): with its integrity the instance draws; with one character of the hash
      // changed the browser refuses the module.
      const snippet = readme.match(/```html\n([\s\S]*?)```/)[1].replaceAll('/stereoflight/', `/ok/${packageName}/`);
      const page = (body) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>SRI</title></head><body>${body}</body></html>`;
      fs.writeFileSync(path.join(work, 'readme-snippet.html'), page(snippet));
      const hash = files['stereoflight.js'];
      const wrong = hash.slice(0, -2) + (hash.at(-2) === 'A' ? 'B' : 'A') + hash.at(-1);
      fs.writeFileSync(path.join(work, 'readme-snippet-wrong.html'), page(snippet.replace(hash, wrong)));
      const good = await openPage(browser, `${origin}/ok/readme-snippet.html`);
      await until(good, drawing, 'stereo-flight', 'the README snippet\'s instance to draw');
      await good.context().close();
      const bad = await openPage(browser, `${origin}/ok/readme-snippet-wrong.html`);
      await bad.waitForTimeout(2000);
      const defined = await bad.evaluate(() => !!customElements.get('stereo-flight'));
      assert(!defined && bad.errors.some((e) => e.includes('integrity')),
        `a wrong hash: element defined ${defined}, errors ${bad.errors.join(' | ')}`);
      await bad.context().close();
      // The README's import map, before the snippet, covers the modules stereoflight.js imports
      // (its own and the glue): as given it draws, and with the glue's or the loader's hash
      // changed the import is refused.
      for (const module of ['pkg/stereoflight.js', 'stereoflight/loader.js', 'stereoflight/instance.js',
        'stereoflight/element.js', 'stereoflight/budget.js', 'stereoflight/options.js', 'stereoflight/log_source.js', 'stereoflight/live_socket.js']) {
        assert(readme.includes(`"/stereoflight/${module}": "${files[module]}"`), `the README's import map lacks ${module}`);
      }
      const importMap = readme.match(/```html\n(<script type="importmap">[\s\S]*?)```/)[1].replaceAll('/stereoflight/', `/ok/${packageName}/`);
      const glue = files['pkg/stereoflight.js'];
      const wrongGlue = glue.slice(0, -2) + (glue.at(-2) === 'A' ? 'B' : 'A') + glue.at(-1);
      fs.writeFileSync(path.join(work, 'readme-import-map.html'), page(importMap + snippet));
      fs.writeFileSync(path.join(work, 'readme-import-map-wrong.html'), page(importMap.replace(glue, wrongGlue) + snippet));
      const mapped = await openPage(browser, `${origin}/ok/readme-import-map.html`);
      await until(mapped, drawing, 'stereo-flight', 'the instance under the import map to draw');
      await mapped.context().close();
      const loader = files['stereoflight/loader.js'];
      const wrongLoader = loader.slice(0, -2) + (loader.at(-2) === 'A' ? 'B' : 'A') + loader.at(-1);
      fs.writeFileSync(path.join(work, 'readme-import-map-wrong-loader.html'), page(importMap.replace(loader, wrongLoader) + snippet));
      for (const [wrongPage, what] of [['readme-import-map-wrong.html', 'glue'], ['readme-import-map-wrong-loader.html', 'loader']]) {
        const badMap = await openPage(browser, `${origin}/ok/${wrongPage}`);
        await badMap.waitForTimeout(2000);
        const mappedDefined = await badMap.evaluate(() => !!customElements.get('stereo-flight'));
        assert(!mappedDefined && badMap.errors.some((e) => e.includes('integrity')),
          `a wrong ${what} hash in the import map: element defined ${mappedDefined}, errors ${badMap.errors.join(' | ')}`);
        await badMap.context().close();
      }
      const manifest = JSON.parse(fs.readFileSync(path.join(packageDir, 'package.json'), 'utf8'));
      assert(manifest.type === 'module' && manifest.types === './stereoflight.d.ts'
        && manifest.exports['.'].types === './stereoflight.d.ts' && manifest.exports['.'].default === './stereoflight.js'
        && packageName === `stereoflight-${manifest.version}`, JSON.stringify(manifest));
    });

    await check('tsc --noEmit passes on the typed example, with the package installed from its tarball (its marked mistakes are errors)', async () => {
      const dir = path.join(work, 'typed');
      const config = ts.getParsedCommandLineOfConfigFile(path.join(dir, 'tsconfig.json'), {}, {
        ...ts.sys, onUnRecoverableConfigFileDiagnostic: (d) => { throw new Error(ts.flattenDiagnosticMessageText(d.messageText, '\n')); },
      });
      const program = ts.createProgram({ rootNames: config.fileNames, options: config.options });
      const diagnostics = ts.getPreEmitDiagnostics(program);
      const text = diagnostics.map((d) => `${d.file ? path.basename(d.file.fileName) : ''}: ${ts.flattenDiagnosticMessageText(d.messageText, '\n')}`);
      assert(diagnostics.length === 0, `tsc: ${text.join('\n')}`);
      const declarations = program.getSourceFiles().map((f) => f.fileName).filter((f) => f.endsWith('stereoflight.d.ts'));
      assert(declarations.length === 1 && declarations[0].includes('node_modules/stereoflight/'),
        `the declarations came from ${declarations}`);
      // Without the declarations' checks the marked lines would not be errors: the same file
      // with each `@ts-expect-error` taken out must have exactly that many errors.
      const source = fs.readFileSync(path.join(dir, 'example.ts'), 'utf8');
      const mark = /^(\s*)\/\/ @ts-expect-error/gm;
      const marked = (source.match(mark) ?? []).length;
      fs.writeFileSync(path.join(dir, 'unmarked.ts'), source.replace(mark, '$1// expected to be an error'));
      const unmarked = ts.createProgram({ rootNames: [path.join(dir, 'unmarked.ts')], options: config.options });
      const errors = ts.getPreEmitDiagnostics(unmarked).length;
      assert(marked >= 5 && errors === marked, `${marked} marked mistakes, ${errors} errors without the marks`);
    });

    await check('the declarations cover every export, method, attribute and event of stereoflight.js, and nothing more', async () => {
      const declared = declarations(path.join(packageDir, 'stereoflight.d.ts'));
      const page = await openPage(browser, `${origin}/ok/${packageName}/examples/plain.html`);
      await until(page, drawing, '#hammerhead', 'the instance to draw');
      const runtime = await page.evaluate(async (url) => {
        const m = await import(url);
        const members = (proto) => Object.getOwnPropertyNames(proto).filter((n) => n !== 'constructor');
        const instance = document.getElementById('hammerhead').instance;
        return {
          exports: Object.keys(m).sort(),
          instance: members(m.Instance.prototype),
          instanceFields: Object.keys(instance),
          element: members(m.StereoFlightElement.prototype),
          elementFields: Object.keys(document.getElementById('hammerhead')),
          attributes: [...m.StereoFlightElement.observedAttributes],
          events: [...m.EVENTS],
          options: [...m.OPTION_KEYS],
        };
      }, `${origin}/ok/${packageName}/stereoflight.js`);
      const same = (what, a, b) => {
        const sa = [...new Set(a)].sort(); const sb = [...new Set(b)].sort();
        const missing = sa.filter((x) => !sb.includes(x)); const extra = sb.filter((x) => !sa.includes(x));
        assert(!missing.length && !extra.length, `${what}: not declared ${JSON.stringify(missing)}, declared but absent ${JSON.stringify(extra)}`);
      };
      same('module exports', runtime.exports, declared.values);
      // Methods and accessors (on the prototype) are declared, every one; a declared property
      // is an accessor or a field a live instance has.
      same('Instance methods', runtime.instance, declared.classes.Instance.filter((n) => !runtime.instanceFields.includes(n)));
      same('StereoFlightElement methods', runtime.element, declared.classes.StereoFlightElement.filter((n) => !runtime.elementFields.includes(n)));
      same('the element\'s attributes', runtime.attributes, declared.interfaces.StereoFlightAttributes);
      same('OPTION_KEYS and Options', runtime.options, declared.interfaces.Options);
      same('the attributes and the options', runtime.attributes, runtime.options);
      same('events', runtime.events, declared.interfaces.StereoFlightEventMap);
      await page.context().close();
    });
  }
} finally {
  await browser.close();
  server.close();
}
finish();

/// The names `stereoflight.d.ts` declares: exported values (consts, functions, classes), each
/// class's members and each interface's keys.
function declarations(file) {
  const source = ts.createSourceFile(file, fs.readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, true);
  const out = { values: [], classes: {}, interfaces: {} };
  const exported = (node) => node.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
  for (const node of source.statements) {
    if (!exported(node)) continue;
    if (ts.isVariableStatement(node)) {
      for (const d of node.declarationList.declarations) out.values.push(d.name.text);
    } else if (ts.isFunctionDeclaration(node)) {
      out.values.push(node.name.text);
    } else if (ts.isClassDeclaration(node)) {
      out.values.push(node.name.text);
      out.classes[node.name.text] = node.members
        .filter((m) => m.name && !ts.isConstructorDeclaration(m)
          && !m.modifiers?.some((x) => x.kind === ts.SyntaxKind.StaticKeyword))
        .map((m) => m.name.text);
    } else if (ts.isInterfaceDeclaration(node)) {
      out.interfaces[node.name.text] = node.members.filter((m) => m.name).map((m) => m.name.text);
    }
  }
  return out;
}
