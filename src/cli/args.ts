// Command-line options of the bake command (design.md 3.3). Every option
// takes both `--name value` and `--name=value`; `--world` is a flag; `--`
// ends the options. Invariants: a successful parse has exactly one scene
// path, a valid mode or none, a frame range A <= B, a positive step.
// Cost: O(arguments).
import { MODES, type Mode } from '../anim/mode';

/** What the bake command was asked to do. */
export interface BakeOptions {
  scene: string;
  mode: Mode | null;
  frames: [number, number] | null;
  step: number;
  world: boolean;
  out: string | null;
  help: boolean;
}

/** The usage text printed for --help and after a usage error. */
export const USAGE = [
  'usage: npm run --silent bake -- SCENE.json [--mode MODE] [--frames A:B] [--step S] [--world] [--out FILE]',
  '',
  '  --mode MODE    interpolate every object with MODE: ' + MODES.join(', '),
  '  --frames A:B   frames A to B inclusive (default: the scene timeline); negative: --frames=-5:20',
  '  --step S       frame step, a positive number (default 1; fractions give sub-frames)',
  '  --world        also write world matrices',
  '  --out FILE     write the JSON to FILE instead of standard output',
  '  --help         show this text',
].join('\n');

/** Result of {@link parseArgs}: options, or a usage error message. */
export type ArgsResult = { ok: true; options: BakeOptions } | { ok: false; message: string };

const NUMBER = /^-?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?$/;
const VALUED = ['mode', 'frames', 'step', 'out'];

/** Parses the arguments after the script name. */
export function parseArgs(argv: readonly string[]): ArgsResult {
  const o: BakeOptions = { scene: '', mode: null, frames: null, step: 1, world: false, out: null, help: false };
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') {
      positional.push(...argv.slice(i + 1));
      break;
    }
    if (arg === '-h' || arg === '--help') {
      o.help = true;
      continue;
    }
    if (!arg.startsWith('-') || arg === '-') {
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq < 0 ? undefined : eq);
    if (!arg.startsWith('--') || (!VALUED.includes(name) && name !== 'world')) return fail(`unknown option ${arg}`);
    if (name === 'world') {
      if (eq >= 0) return fail('--world takes no value');
      o.world = true;
      continue;
    }
    const value = eq >= 0 ? arg.slice(eq + 1) : argv[++i];
    if (value === undefined) return fail(`--${name} needs a value`);
    const error = apply(o, name, value);
    if (error) return fail(error);
  }
  if (o.help) return { ok: true, options: o };
  if (positional.length !== 1) return fail(positional.length === 0 ? 'no scene file given' : `expected one scene file, got ${positional.length}: ${positional.join(' ')}`);
  o.scene = positional[0];
  return { ok: true, options: o };
}

function apply(o: BakeOptions, name: string, value: string): string | null {
  if (name === 'out') {
    if (value === '') return '--out needs a file name';
    o.out = value;
  } else if (name === 'mode') {
    if (!(MODES as readonly string[]).includes(value)) return `unknown mode "${value}" (modes: ${MODES.join(', ')})`;
    o.mode = value as Mode;
  } else if (name === 'step') {
    const s = NUMBER.test(value) ? Number(value) : NaN;
    if (!(s > 0) || !Number.isFinite(s)) return `--step needs a positive number, got "${value}"`;
    o.step = s;
  } else {
    const m = /^([^:]+):([^:]+)$/.exec(value);
    const a = m && NUMBER.test(m[1]) ? Number(m[1]) : NaN;
    const b = m && NUMBER.test(m[2]) ? Number(m[2]) : NaN;
    if (!Number.isFinite(a) || !Number.isFinite(b)) return `--frames needs A:B with two numbers, got "${value}"`;
    if (a > b) return `--frames needs A <= B, got ${value}`;
    o.frames = [a, b];
  }
  return null;
}

function fail(message: string): ArgsResult {
  return { ok: false, message };
}
