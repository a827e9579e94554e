// What the live browser test and the live benchmark share: a free port, and the samples a
// pymavlink vehicle (tests/mavlink/vehicle.py) streams, made from a fixture log by
// `stereoflight log --out`.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';

/// The repository's root.
export const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// A TCP port free on 127.0.0.1 now.
export function freePort() {
  return new Promise((resolve) => {
    const server = net.createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/// The fixture log at `fixture` (under the repository) as the vehicle's samples file, in a
/// folder of its own (returned too, to remove at the end); exits the script if `bin` cannot
/// read the log.
export function vehicleSamples(bin, fixture, prefix) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), prefix));
  const samples = path.join(dir, `${path.basename(fixture)}.json`);
  const made = spawnSync(bin, ['log', path.join(root, fixture), '--out', samples]);
  if (made.status !== 0) {
    console.error(`cannot make the samples: ${made.stderr}`);
    process.exit(2);
  }
  return { dir, samples };
}
