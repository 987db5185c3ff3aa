// npm run presets [-- --runs runs --out public/presets.json]
// The gallery: the best genome of each type from the thesis baseline, and the best walker of each
// walk configuration, each replayed for 30 s; first the walker found by 2 of its configuration's 3
// seeds (the tests read it first), then walking first, then by distance without a fall (the page
// opens on FEATURED's first, src/core/presets.ts). Writes a small
// JSON file that the page and a test read. A configuration with no runs here keeps its presets from
// the file, replayed again so that their summary and gait are today's classifier's (the runs of
// every configuration need not be on one machine).
import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import type { EvolutionRun } from '../core/evolution.ts';
import { curate, type Preset } from '../core/presets.ts';
import { parseJsonText } from '../core/schemas.ts';
import { resolveSettings } from '../core/settings.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import type { AmmoModule } from '../physics/ammo.ts';
import { REPLAY_SECONDS, replayWalker } from '../physics/replay.ts';
import { missedBars, robustnessReport } from '../physics/robustness.ts';
import { simulate } from '../physics/simulate.ts';
import { parseCommand, runMain } from './cli.ts';
import { readRun } from './run-file.ts';
import { checkOutputPath, readBoundedText, writeAtomically } from './file-io.ts';

/** Configurations whose best walker goes into the gallery, with the name it gets there (of a
 *  configuration's runs, for a walker on a free pelvis the one that misses fewest of its issue's
 *  bars, then the best by rank). The one that `leadsTheFile` comes first (the walker found by 2 of
 *  its configuration's 3 seeds); the rest follow best first. */
const SOURCES: { config: string; name: (type: number) => string; description: string; leadsTheFile?: true }[] = [
  {
    config: 'walk-balance-signed',
    name: () => "Walker that balances on its own, SIMBICON's feedback signs (type 7)",
    description:
      "Free pelvis held by a stable PD, internal torques, anatomical knees, feet that grip; a balancing state machine, CMA-ES, trained pushed (two trials' pushes drawn afresh each generation) and on ±5° slopes, the worst trial counted, its balance feedback searched with SIMBICON's signs (the swing foot placed further ahead the further ahead and faster the pelvis goes).",
    leadsTheFile: true,
  },
  {
    config: 'walk-person',
    name: () => 'A body with a trunk and ankles (type 8)',
    description:
      "A 61 kg trunk on the hips and feet on actuated ankles; type 7's balance, its torques through a 40 ms activation, effort counted in F; CMA-ES on level ground. It lands on its heels, rolls to the toe and has double support in every stride, but a flight in some (between walking and running), its feet slide and it falls on slopes (docs/RESULTS.md §6).",
  },
  {
    config: 'walk-person-smooth',
    name: () => 'A body with a trunk and smooth joints (type 8)',
    description:
      "The body with a trunk and ankles, its joints on a stable PD whose targets move through a 40 ms lag, effort and torque changes counted in F; CMA-ES on level ground. It walks (double support in every stride, no flight), lands on its heel in every step with a person's step length and cadence, and takes every push of 150 N; but its stance knee stays bent (39°), its torques still change by 11 N·m a step, it rests its ankles on their stop 30 % of the time, and it falls on slopes (docs/RESULTS.md §6.1). Seed 2.",
  },
  {
    config: 'walk-person-smoother',
    name: () => 'A body with a trunk and smoother joints (type 8)',
    description:
      "The body with smooth joints, its torque changes charged twice as much. It walks (double support in every stride, no flight), lands on its heel, stands on a nearly straight knee (5.5° at mid-stance) and its hip and knee follow a person's curves (r 0.92 and 0.897), at a cost of transport of 0.17; but its trunk pitches up to 0.37 rad, its steps are short (0.58 leg lengths), its torques still change by 6.2 N·m a step, its ankles rest on their stop 10 % of the time, and it takes 7 of 10 pushes of 150 N (docs/RESULTS.md §6.1). One seed of three. Seed 3.",
  },
  {
    config: 'walk-balance',
    name: () => 'Walker that balances on its own (type 7)',
    description:
      'Free pelvis held by a stable PD, internal torques, anatomical knees, torques as impulses (feet that grip); a balancing state machine, CMA-ES, trained pushed and on ±5° slopes, same-foot steps charged.',
  },
  {
    config: 'walk-balance-drawn-mean-worst',
    name: () => 'Walker that balances on its own, pushes drawn (type 7)',
    description:
      "As the walker that balances on its own, trained with two of its pushed trials drawn afresh each generation and F the mean of the trials' mean and their worst.",
  },
  {
    config: 'walk-robust',
    name: () => 'Walker on its own, trained pushed (type 7)',
    description:
      'Free pelvis, internal torques, anatomical knees; a balancing state machine, CMA-ES, each evaluation also pushed and on ±5° slopes.',
  },
  {
    config: 'walk-free-pelvis',
    name: () => 'Walker on its own (type 7)',
    description: 'Free pelvis, internal torques, anatomical knees: nothing holds it up; a balancing state machine, CMA-ES.',
  },
  {
    config: 'walk',
    name: () => 'Walker (type 6, walk)',
    description: 'State machine with foot contact, CMA-ES, anatomical knee, stop at a fall, gait term.',
  },
  {
    config: 'walk-thesis-knee',
    name: () => "Walker, thesis's knee (type 6)",
    description: "As the walker, with the thesis's free knee (−π..π).",
  },
  {
    config: 'walk-joint-torques',
    name: () => 'Walker, internal torques (type 6)',
    description: 'As the walker, with joint-mode torques.',
  },
  { config: 'thesis', name: (t) => `Thesis type ${t}`, description: "The thesis's GA and fitness, 1000 generations of 50." },
];

runMain('presets', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run presets --',
    summary: 'Writes the gallery: the best walker of each type of the experiment runs, replayed for 30 s, best first.',
    flags: {
      runs: { type: 'string', value: 'DIR', help: 'the experiment runs', defaultText: 'runs' },
      out: { type: 'string', value: 'FILE.json', help: 'the gallery file', defaultText: 'public/presets.json' },
    },
  });
  const runsDirectory = args.runs ?? 'runs';
  const out = args.out ?? 'public/presets.json';
  checkOutputPath(out);
  const ammo = await loadAmmoNode();
  const before: Preset[] = existsSync(out) ? (parseJsonText(readBoundedText(out)) as Preset[]) : [];
  /** A source's presets: the best walker of each type of its runs here, else those it has in the
   *  file, their replay summarised again (deterministic: only what the summary reads can change). */
  const presetsOf = (source: (typeof SOURCES)[number]): Preset[] => {
    const directory = join(runsDirectory, source.config);
    if (!existsSync(directory)) {
      const kept = before
        .filter((p) => p.name === source.name(p.type))
        .map((p) => ({ ...p, replay: replayWalker(ammo, p.type, p.genes, resolveSettings(p.settings)).summary }));
      if (kept.length > 0)
        process.stdout.write(`${source.config}: no runs in ${runsDirectory}; kept its ${kept.length} preset(s)\n`);
      return kept;
    }
    const runs = readdirSync(directory)
      .filter((f) => /^type\d+-seed\d+\.json$/.test(f))
      .map((f) => readRun(join(directory, f)))
      .filter((r): r is EvolutionRun & { best: NonNullable<EvolutionRun['best']> } => r.best !== null);
    const byType = new Map<number, Preset>();
    // A walker on a free pelvis is first judged by how many of the free-pelvis issue's bars it misses.
    const misses = new Map<Preset, number>();
    const better = (a: Preset, b: Preset) =>
      misses.get(a) !== misses.get(b) ? misses.get(a)! < misses.get(b)! : rank(a) > rank(b);
    for (const run of runs) {
      const preset = toPreset(ammo, run, source.name(run.settings.type), `${source.description} Seed ${run.settings.seed}.`);
      if (preset.settings.pelvis === 'free')
        misses.set(preset, missedBars(robustnessReport(ammo, preset.type, preset.genes, preset.settings)).length);
      const kept = byType.get(run.settings.type);
      if (!kept || better(preset, kept)) byType.set(run.settings.type, preset);
    }
    return [...byType.values()].sort((a, b) => a.type - b.type);
  };
  const presets: Preset[] = [];
  const leading = new Set<Preset>();
  for (const source of SOURCES) {
    const found = presetsOf(source);
    presets.push(...found);
    if (source.leadsTheFile) for (const p of found) leading.add(p);
  }
  // The best walker first, after the one that leads the file.
  presets.sort((a, b) => Number(leading.has(b)) - Number(leading.has(a)) || rank(b) - rank(a));
  const gallery = curate(presets);
  writeAtomically(
    out,
    `${JSON.stringify(gallery, null, 1)}
`,
  );
  for (const p of gallery) {
    process.stdout.write(
      `${p.name}: F ${p.fitness}; ${REPLAY_SECONDS} s: ${p.replay.distance.toFixed(2)} m, ${p.replay.steps} steps ` +
        `(${p.replay.alternatingSteps} alternating), ${p.replay.fallTime === null ? 'no fall' : `fell at ${p.replay.fallTime.toFixed(2)} s`}, ${p.replay.gait}\n`,
    );
  }
  process.stdout.write(`wrote ${gallery.length} presets to ${out}\n`);
});

/** Walking first, then distance without falling. */
function rank(p: Preset): number {
  return (p.replay.gait === 'walking' ? 1000 : 0) + (p.replay.fallTime === null ? 100 : 0) + p.replay.distance;
}

function toPreset(
  ammo: AmmoModule,
  run: EvolutionRun & { best: NonNullable<EvolutionRun['best']> },
  name: string,
  description: string,
): Preset {
  const settings = run.settings.simulation;
  const evaluation = simulate(ammo, run.settings.type, run.best.genes, settings);
  return {
    name,
    description,
    type: run.settings.type,
    settings,
    genes: run.best.genes,
    fitness: evaluation.fitness,
    replay: replayWalker(ammo, run.settings.type, run.best.genes, settings).summary,
  };
}
