// The share-link codec (web/src/ui/share.ts) against hostile input, in Node (which has the same
// CompressionStream('deflate-raw') as browsers). The TypeScript source is transpiled on the fly
// with the project's own TypeScript, so this tests exactly the code the page ships.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { deflateRawSync } from 'node:zlib';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(here, '..', 'web', 'package.json'));
const ts = require(process.env.OLLEY_TYPESCRIPT ?? 'typescript');
const src = readFileSync(join(here, '..', 'web', 'src', 'ui', 'share.ts'), 'utf8');
const js = ts.transpileModule(src, {
  compilerOptions: { module: ts.ModuleKind.ESNext, target: ts.ScriptTarget.ES2022 },
}).outputText;
const share = await import(`data:text/javascript;base64,${Buffer.from(js).toString('base64')}`);

const b64url = (buf) => Buffer.from(buf).toString('base64url');
const frag = (obj) => `#s1=${b64url(deflateRawSync(Buffer.from(typeof obj === 'string' ? obj : JSON.stringify(obj))))}`;
const study = {
  version: 1,
  name: 'x',
  vehicle: 'default',
  variables: [{ id: 'a', lower: -1.5, upper: 2, enabled: true }],
  objectives: [],
  constraints: [],
  algorithm: { doe_size: 8, population: 4, generations: 2, seed: 7 },
};

describe('share-link codec', () => {
  test('round trip is exact, with and without selected designs', async () => {
    for (const payload of [{ study }, { study, selected: [3, 0, 41] }]) {
      const f = await share.encodeShare(payload);
      assert.match(f, /^s1=[A-Za-z0-9_-]+$/);
      const r = await share.decodeShare(`#${f}`);
      assert.equal(r.ok, true);
      assert.deepEqual(r.payload, payload);
    }
  });

  test('a vehicle carrying real .tir files on both axles round-trips within MAX_FRAGMENT_CHARS', async () => {
    const root = join(here, '..', 'crate', 'core');
    for (const f of ['src/tyre/magic_formula/testdata/teasit_fsae_mf62_left.tir', 'data/tyres/mf61_205_55r16.tir']) {
      const tir = readFileSync(join(root, f), 'utf8');
      const tyre = { model: { type: 'magic_formula', tir }, unloaded_radius: 0.3, vertical_stiffness: 2e5 };
      const payload = { study: { ...study, vehicle: { front: { wheel: { tyre } }, rear: { wheel: { tyre } } } } };
      const fragment = await share.encodeShare(payload);
      // Deflate finds the second copy in its 32 KB window: the link is shorter than one file.
      assert.ok(fragment.length < tir.length && fragment.length < share.MAX_FRAGMENT_CHARS, `${f}: ${fragment.length}`);
      const r = await share.decodeShare(`#${fragment}`);
      assert.equal(r.ok, true);
      assert.equal(r.payload.study.vehicle.rear.wheel.tyre.model.tir, tir);
      assert.deepEqual(r.payload, payload);
    }
  });

  test('base64url agrees with Node for every length mod 3', () => {
    for (let n = 0; n < 40; n++) {
      const bytes = Uint8Array.from({ length: n }, (_, i) => (i * 97 + 13) & 255);
      assert.equal(share.toBase64Url(bytes), b64url(bytes));
      assert.deepEqual(Array.from(share.fromBase64Url(b64url(bytes))), Array.from(bytes));
    }
  });

  test('the browser encoder is interoperable with zlib raw deflate', async () => {
    const r = await share.decodeShare(frag({ study }));
    assert.equal(r.ok, true);
    assert.deepEqual(r.payload.study, study);
  });

  const hostile = {
    'no payload': '#results',
    'bad alphabet': '#s1=abc$%def',
    'impossible length': '#s1=abcde',
    'random bytes': `#s1=${b64url(Buffer.from('not a deflate stream at all, just text'))}`,
    empty: '#s1=',
    'newer format': '#s7=AAAA',
    'not JSON': frag('{"study": {'),
    'JSON array': frag('[1,2,3]'),
    'study not an object': frag({ study: 'default' }),
    'selected not integers': frag({ study, selected: [1.5, -2] }),
    'selected too many': frag({ study, selected: Array.from({ length: 5000 }, (_, i) => i) }),
    'invalid UTF-8': `#s1=${b64url(deflateRawSync(Buffer.from([0x7b, 0xff, 0xfe, 0x7d])))}`,
    'deflate bomb': `#s1=${b64url(deflateRawSync(Buffer.alloc(16 * 1024 * 1024, 32)))}`,
    'too long': `#s1=${'A'.repeat(share.MAX_FRAGMENT_CHARS + 4)}`,
  };
  for (const [name, hash] of Object.entries(hostile)) {
    test(`hostile fragment: ${name} → readable message`, async () => {
      const r = await share.decodeShare(hash);
      assert.equal(r.ok, false);
      assert.ok(r.message.length > 10 && /^[A-Z]/.test(r.message), r.message);
    });
  }

  test('truncation at every length fails cleanly or decodes the exact study', async () => {
    const f = `#${await share.encodeShare({ study })}`;
    for (let n = 1; n < f.length; n++) {
      const r = await share.decodeShare(f.slice(0, n));
      if (r.ok) assert.deepEqual(r.payload.study, study);
      else assert.ok(r.message.length > 10);
    }
  });

  test('__proto__ in the payload does not pollute prototypes', async () => {
    const r = await share.decodeShare(frag('{"study":{"__proto__":{"polluted":1},"version":1}}'));
    assert.equal(r.ok, true);
    assert.equal({}.polluted, undefined);
  });
});
