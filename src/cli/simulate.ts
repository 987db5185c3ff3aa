// npm run simulate -- --type T --genes g1,g2,... [--seconds S] [--dt D] [--torque segment|joint]
//   [--phase seed|half-period] [--knee thesis|anatomical] [--stop-at-fall] [--gait-reward] [--trace] [--json]
//   [--from FILE.json]   (replay the best genome of an evolve output file)
import { readFileSync } from 'node:fs';
import { classifyGait } from '../core/diagnostics.ts';
import { parseIndividualType, validateGenes } from '../core/genome.ts';
import { resolveSettings, settingsForType } from '../core/settings.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { simulate } from '../physics/simulate.ts';
import { UsageError, parseOptions, runMain } from './cli.ts';

runMain('simulate', async () => {
  const args = parseOptions(process.argv.slice(2), {
    type: { type: 'string' },
    genes: { type: 'string' },
    from: { type: 'string' },
    seconds: { type: 'string' },
    dt: { type: 'string' },
    iterations: { type: 'string' },
    torque: { type: 'string' },
    phase: { type: 'string' },
    knee: { type: 'string' },
    'stop-at-fall': { type: 'boolean' },
    'gait-reward': { type: 'boolean' },
    trace: { type: 'boolean' },
    json: { type: 'boolean' },
  });
  let typeValue: unknown = args.type;
  let genesValue: unknown[] | undefined = args.genes?.split(',').map((g) => (g.trim() === '' ? g : Number(g)));
  let fileSettings: Record<string, unknown> = {};
  if (args.from) {
    const saved = readJson(args.from) as { best?: { type?: unknown; genes?: unknown }; settings?: { simulation?: Record<string, unknown> } };
    if (!saved.best || !Array.isArray(saved.best.genes)) throw new UsageError(`${args.from} has no best genome`);
    typeValue ??= saved.best.type;
    genesValue ??= saved.best.genes;
    fileSettings = saved.settings?.simulation ?? {};
  }
  if (typeValue === undefined) throw new UsageError('--type is required (1..5)');
  if (!genesValue) throw new UsageError('--genes is required (comma-separated numbers)');
  const type = parseIndividualType(typeof typeValue === 'string' ? Number(typeValue) : typeValue);
  // Keep what the user typed for the error message when a gene is not a number.
  const raw = args.genes?.split(',');
  const genes = validateGenes(type, genesValue.map((g, i) => (Number.isNaN(g) && raw ? raw[i] : g)));
  // A run file carries its settings (one without a dt means the old default); a new walk takes its type's step.
  const settingsFrom = args.from ? resolveSettings : (partial: Parameters<typeof resolveSettings>[0]) => settingsForType(type, partial);
  const settings = settingsFrom({
    ...fileSettings,
    seconds: args.seconds ?? fileSettings.seconds,
    dt: args.dt ?? fileSettings.dt,
    solverIterations: args.iterations ?? fileSettings.solverIterations,
    torqueMode: args.torque ?? fileSettings.torqueMode,
    phaseMode: args.phase ?? fileSettings.phaseMode,
    knee: args.knee ?? fileSettings.knee,
    stopAtFall: args['stop-at-fall'] ?? fileSettings.stopAtFall,
    gaitReward: args['gait-reward'] ?? fileSettings.gaitReward,
  });
  const ammo = await loadAmmoNode();
  const result = simulate(ammo, type, genes, settings, { trace: args.trace ?? false });
  if (args.json) {
    const { reference: _reference, poses: _poses, ...printed } = result;
    process.stdout.write(`${JSON.stringify(printed)}\n`);
    return;
  }
  const m = result.modules;
  const d = result.diagnostics;
  const lines = [
    `type ${type}, ${genes.length} genes, ${settings.seconds} s at dt ${settings.dt.toPrecision(4)} s`,
    `F = ${result.fitness}   (H ${m.H.toFixed(4)}, V ${m.V.toFixed(4)}, D ${m.D.toFixed(4)}, S ${m.S.toFixed(4)}, PA ${m.PA.toFixed(4)})`,
    `distance ${d.distance.toFixed(3)} m, mean speed ${d.meanSpeed.toFixed(3)} m/s, steps ${d.steps} (${d.alternatingSteps} alternating), ` +
      `fall ${d.fallTime === null ? 'none' : `at ${d.fallTime.toFixed(3)} s`}${d.nonFinite ? ', physics went non-finite: F = 0' : ''}`,
    `gait: ${classifyGait(d, result.reference.pelvisHeight)} (both feet up ${(100 * d.flightFraction).toFixed(0)}% of the time, ` +
      `feet slid ${d.stanceSlip.toFixed(2)} m while down, lowest pelvis ${d.minPelvisHeight.toFixed(3)} m)`,
  ];
  process.stdout.write(`${lines.join('\n')}\n`);
});

function readJson(path: string): unknown {
  let text: string;
  try {
    text = readFileSync(path, 'utf8');
  } catch {
    throw new UsageError(`cannot read ${path}`);
  }
  try {
    return JSON.parse(text);
  } catch {
    throw new UsageError(`${path} is not valid JSON`);
  }
}
