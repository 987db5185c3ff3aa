// npm run simulate -- --type T --genes g1,g2,... [simulation flags] [--trace] [--json]
//   [--from FILE.json]   (a genome file, a preset or an evolve run's best); --help lists every flag.
import { classifyGait } from '../core/diagnostics.ts';
import { parseIndividualType, validateGenes } from '../core/genome.ts';
import { parseDecimal, pushesAfterEnd, resolveSettings } from '../core/settings.ts';
import { settingsForType } from '../core/individual-types.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { simulate } from '../physics/simulate.ts';
import { INDIVIDUAL_TYPES, type GaitDiagnostics } from '../core/types.ts';
import { UsageError, parseCommand, runMain, type Command, type FlagTable } from './cli.ts';
import { readWalkFile } from './run-file.ts';
import { simulationFlags, simulationOverrides } from './simulation-flags.ts';

const COMMAND = {
  usage: 'npm run simulate --',
  summary: 'Simulates one genome and prints its F, fitness modules and gait.',
  flags: {
    type: { type: 'string', value: 'T', help: `individual type, one of ${INDIVIDUAL_TYPES.join(', ')}` },
    genes: { type: 'string', value: 'G1,G2,…', help: 'the genome, comma-separated (negative numbers as they are)' },
    from: {
      type: 'string',
      value: 'FILE.json',
      help: "replay a genome file: the page's export, a preset, or an evolve run's best (its settings too)",
    },
    ...simulationFlags(),
    trace: { type: 'boolean', help: 'record every step (with --json)' },
    json: { type: 'boolean', help: 'print the result as JSON' },
  },
} as const satisfies Command<FlagTable>;

runMain('simulate', async () => {
  const args = parseCommand(process.argv.slice(2), COMMAND);
  let typeValue: unknown = args.type;
  // Genes read as links read them: decimals only (no hex), the text kept for the message otherwise.
  let genesValue: unknown[] | undefined = args.genes?.split(',').map((g) => parseDecimal(g.trim()) ?? g);
  let fileSettings: Record<string, unknown> = {};
  if (args.from) {
    const { walk } = readWalkFile(args.from);
    typeValue ??= walk.type;
    genesValue ??= walk.genes;
    fileSettings = { ...walk.settings };
  }
  if (typeValue === undefined) throw new UsageError(`--type is required (one of ${INDIVIDUAL_TYPES.join(', ')})`);
  if (!genesValue) throw new UsageError('--genes is required (comma-separated numbers)');
  const type = parseIndividualType(typeof typeValue === 'string' ? Number(typeValue) : typeValue);
  const genes = validateGenes(type, genesValue);
  // A file carries its settings (one without a dt means the old default); a new walk takes its type's.
  const overrides = simulationOverrides(args);
  const settings = args.from ? resolveSettings({ ...fileSettings, ...overrides }) : settingsForType(type, overrides);
  const late = pushesAfterEnd(settings);
  if (late.length > 0)
    process.stderr.write(
      `simulate: ${late.length === 1 ? 'a push starts' : `${late.length} pushes start`} after the ${settings.seconds} s evaluation ends (at ${late.map((p) => `${p.time} s`).join(', ')}): F does not feel ${late.length === 1 ? 'it' : 'them'}; a 30 s replay (the page, robustness) does\n`,
    );
  const ammo = await loadAmmoNode();
  const result = simulate(ammo, type, genes, settings, { trace: args.trace ?? false });
  if (args.json) {
    // The reference is the start pose F is measured against; poses are for drawing only.
    const { poses: _poses, ...printed } = result;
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
    `gait: ${classifyGait(d, result.reference.pelvisHeight)} (contact by ${settings.contact}; both feet up ${(100 * d.flightFraction).toFixed(0)}% of the time, ` +
      `lowest pelvis ${d.minPelvisHeight.toFixed(3)} m)`,
    `strides ${d.strides}: double support in ${d.stridesWithDoubleSupport}, a flight in ${d.stridesWithFlight} ` +
      `(longest ${(1000 * (d.longestFlight ?? 0)).toFixed(0)} ms)`,
    slipLine(d),
  ];
  process.stdout.write(`${lines.join('\n')}\n`);
});

/** The two slip measures, in m and as a share of the distance walked. */
function slipLine(d: GaitDiagnostics): string {
  const share = (slip: number) =>
    d.distance === 0 ? '' : ` (${((100 * slip) / Math.abs(d.distance)).toFixed(1)}% of the distance)`;
  const centres = `foot centres' travel while down ${d.stanceSlip.toFixed(2)} m${share(d.stanceSlip)}`;
  if (d.contactSlip === undefined) return `slip: ${centres}; at the contact points not measured (--contact manifold)`;
  return (
    `slip at the contact points ${d.contactSlip.toFixed(2)} m${share(d.contactSlip)}: left ${d.leftContactSlip!.toFixed(2)} m, ` +
    `right ${d.rightContactSlip!.toFixed(2)} m; ${centres}`
  );
}
