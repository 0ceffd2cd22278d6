import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = path.resolve(import.meta.dirname, '../..');
const TYPES = import.meta.dirname;
const TSC = path.join(ROOT, 'node_modules/typescript/bin/tsc');

/** Runs tsc in the repo root: its exit status and its output (tsc reports errors on stdout). */
function tsc(args) {
  try {
    const output = execFileSync(process.execPath, [TSC, ...args], { cwd: ROOT, encoding: 'utf8', stdio: 'pipe' });
    return { status: 0, output };
  } catch (error) {
    if (typeof error.status !== 'number') throw error;
    return { status: error.status, output: `${error.stdout ?? ''}${error.stderr ?? ''}` };
  }
}

describe('TypeScript declarations (types/*.d.ts)', () => {
  it('type-check a consumer of every package export (test/types/consumer.ts)', { timeout: 30_000 }, () => {
    const { status, output } = tsc(['-p', 'test/types/tsconfig.json']);
    if (status !== 0) console.error(output);
    expect(output).toBe('');
    expect(status).toBe(0);
  });

  it('reject the consumer with one wrong line in it, so the check above is not vacuous', { timeout: 30_000 }, () => {
    // A copy beside the original (so './scene.glsl' and the package name resolve the same),
    // with one line the declarations must refuse: `time` is a number or null.
    const stem = `.broken-${process.pid}`;
    const file = path.join(TYPES, `${stem}.ts`);
    const config = path.join(TYPES, `${stem}.tsconfig.json`);
    const wrong = 'export const wrong: string = el.time;';
    fs.writeFileSync(file, `${fs.readFileSync(path.join(TYPES, 'consumer.ts'), 'utf8')}\n${wrong}\n`);
    // Third-party declarations were checked by the test above: skipped here, for speed.
    fs.writeFileSync(
      config,
      JSON.stringify({ extends: './tsconfig.json', compilerOptions: { skipLibCheck: true }, include: [`${stem}.ts`] }),
    );
    try {
      const { status, output } = tsc(['-p', path.relative(ROOT, config), '--pretty', 'false']);
      const errors = output.split('\n').filter((line) => /error TS\d+/.test(line));
      if (errors.length !== 1) console.error(output);
      expect(status).not.toBe(0);
      expect(errors).toHaveLength(1);
      const lastLine = fs.readFileSync(file, 'utf8').trimEnd().split('\n').length;
      expect(errors[0]).toContain(`${stem}.ts(${lastLine},`);
      expect(errors[0]).toContain("error TS2322: Type 'number | null' is not assignable to type 'string'");
    } finally {
      fs.rmSync(file, { force: true });
      fs.rmSync(config, { force: true });
    }
  });
});
