// npm run bench [-- --json] [--repeats N] [--evaluations N] [--workers W]
// Speed figures (medians of several repeats; the machine is shared and noisy, so read ratios):
// single-thread evaluations/s and µs per physics step per type at its default step, in the thread's CPU time,
// beside a bare ammo.js loop of the same world (bare · project · bare in each repeat), driven by
// sines and by the evaluations' own torques, the cost of reading the contact manifolds, the saving
// of arming the limits only near them, the person body in 3D beside the planar one (simulated
// seconds per CPU second, both held by a PD), the worst joint-limit overrun, the cost of building and
// freeing one world, evaluations/s with 1 worker and with all workers with the parallel efficiency,
// and the wall time of a thesis-sized run.
import { FALL_HEIGHT_FRACTION } from '../core/constants.ts';
import { randomGenes, typeInfo } from '../core/genome.ts';
import { Random } from '../core/random.ts';
import { type SimulationSettings, stepsPerRun } from '../core/settings.ts';
import type { BodyDescription } from '../core/body.ts';
import { bodyOf, ownBody, settingsForType } from '../core/individual-types.ts';
import { personBody, personBody3d } from '../core/bodies.ts';
import { createHoldPoseController, personHoldGains } from '../core/controllers/hold-pose.ts';
import type { IndividualType } from '../core/types.ts';
import { INDIVIDUAL_TYPES } from '../core/types.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { HumanoidWorld } from '../physics/humanoid.ts';
import { simulate } from '../physics/simulate.ts';
import { replayTorques } from './bench-loops.ts';
import { EvaluatorPool } from '../../workers/pool.ts';
import { defaultWorkerCount, maxWorkerCount, spawnNodeWorker, workersHelp } from '../../workers/node/spawn.ts';
import { median } from '../core/statistics.ts';
import { parseCommand, ruledNumber, runMain } from './cli.ts';
import { processCpuMilliseconds, singleThreadClock } from './thread-clock.ts';

/** Amplitude of the bare loop's torques, N·m: the thesis's largest (its Table 4). */
const BARE_TORQUE = 80;
/** A thesis-sized GA run: 1000 generations of 50, the elite of each generation after the first kept. */
const THESIS_RUN_EVALUATIONS = 50 * 1000 - 999;

runMain('bench', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run bench --',
    summary: 'Speed figures: evaluations/s per type on one thread, the joint limits, world build cost, the worker pool.',
    flags: {
      json: { type: 'boolean', help: 'print the figures as JSON too' },
      repeats: { type: 'string', value: 'N', help: 'repeats per figure (medians)', defaultText: '5' },
      evaluations: { type: 'string', value: 'N', help: 'evaluations per repeat', defaultText: '20' },
      workers: {
        type: 'string',
        value: 'W',
        help: `the pool figure's ${workersHelp()}`,
        defaultText: 'max(2, logical cores − 1)',
      },
    },
  });
  const repeats = ruledNumber(args.repeats, 'repeats', { integer: true, min: 1, max: 100 }) ?? 5;
  const perRepeat = ruledNumber(args.evaluations, 'evaluations', { integer: true, min: 1, max: 10_000 }) ?? 20;
  const workers =
    ruledNumber(args.workers, 'workers', { integer: true, min: 1, max: maxWorkerCount() }) ??
    Math.min(Math.max(2, defaultWorkerCount()), maxWorkerCount());
  const log = (line: string) => {
    if (!args.json) process.stdout.write(`${line}\n`);
  };
  const ammo = await loadAmmoNode();
  const rng = new Random(1);
  // The figures are of the one thread that evaluates; the process's CPU time, which also counts
  // V8's compiler and garbage-collector threads, is printed beside the ratios.
  const clock = singleThreadClock();
  /** CPU time of `run` on both clocks, ms; the process's read innermost, so that its window holds
   *  none of the thread clock's file reads (abCost reads the process's alone, per evaluation). */
  const timed = (run: () => void) => {
    const threadStart = clock.read();
    const processStart = processCpuMilliseconds();
    run();
    const processMs = processCpuMilliseconds() - processStart;
    return { ms: clock.read() - threadStart, processMs };
  };
  log(
    `settings: 4 s evaluations at each type's default step, ${repeats} repeats of ${perRepeat}; ` +
      `one thread's figures in ${clock.name === 'thread' ? "the thread's own" : "the process's (this system gives no per-thread clock)"} CPU time`,
  );

  /** The floor: the same world stepped with torques only (no controller, guard, substeps, reads,
   *  trace or fitness; the torques through ammo.js's bindings, as a plain ammo.js loop applies
   *  them), driven by sines of the thesis's largest amplitude. */
  const bareEvaluation = (settings: SimulationSettings, body?: BodyDescription): void => {
    const steps = stepsPerRun(settings);
    // The ankles of a body that has them are held at no torque.
    const torques = { leftThigh: 0, rightThigh: 0, leftShin: 0, rightShin: 0, leftFoot: 0, rightFoot: 0 };
    const world = new HumanoidWorld(ammo, body ? { ...settings, body } : settings);
    try {
      for (let k = 0; k < steps; k++) {
        const phase = 2 * Math.PI * k * settings.dt;
        torques.leftThigh = BARE_TORQUE * Math.sin(phase);
        torques.rightThigh = -torques.leftThigh;
        torques.leftShin = BARE_TORQUE * Math.cos(phase);
        torques.rightShin = -torques.leftShin;
        world.applyTorques(torques);
        world.stepUnguarded();
      }
    } finally {
      world.destroy();
    }
  };

  const single: Record<
    string,
    {
      dt: number;
      evaluationsPerSecond: number;
      microsecondsPerStep: number;
      bareEvaluationsPerSecond: number;
      ratioToBare: number;
      ratioToBareSameTorques: number;
      /** The ratio to the bare loop in the process's CPU time (every thread). */
      processRatioToBare: number;
    }
  > = {};
  for (const type of INDIVIDUAL_TYPES) {
    const settings = settingsForType(type);
    const body = ownBody(type);
    const steps = stepsPerRun(settings);
    const genomes = Array.from({ length: perRepeat }, () => randomGenes(type, rng));
    const appliedTorques = genomes.map((genes) =>
      simulate(ammo, type, genes, settings, { trace: true }).trace!.map((s) => s.torques),
    );
    bareEvaluation(settings, body);
    const project: number[] = [];
    const bare: number[] = [];
    // Each repeat's ratios are of its own batches, bare · project · bare: the load then falls alike
    // on the project and on the mean of the bare batches around it.
    const ratios: number[] = [];
    const sameTorquesRatios: number[] = [];
    const processRatios: number[] = [];
    // Each loop timed as a batch: the thread's clock is read from Linux's scheduler statistics,
    // which lag by up to a scheduler tick, too coarse to time one evaluation.
    const bareBatch = () => {
      const sines = timed(() => {
        for (let i = 0; i < perRepeat; i++) bareEvaluation(settings, body);
      });
      const replayed = timed(() => {
        for (let i = 0; i < perRepeat; i++) replayTorques(ammo, settings, appliedTorques[i]!, 'bare', body);
      });
      return { bareMs: sines.ms / perRepeat, bareProcessMs: sines.processMs / perRepeat, sameTorquesMs: replayed.ms / perRepeat };
    };
    for (let r = 0; r < repeats; r++) {
      const before = bareBatch();
      const time = timed(() => {
        for (const genes of genomes) simulate(ammo, type, genes, settings);
      });
      const projectMs = time.ms / perRepeat;
      const after = bareBatch();
      project.push(projectMs);
      bare.push(before.bareMs, after.bareMs);
      ratios.push((before.bareMs + after.bareMs) / 2 / projectMs);
      sameTorquesRatios.push((before.sameTorquesMs + after.sameTorquesMs) / 2 / projectMs);
      processRatios.push((before.bareProcessMs + after.bareProcessMs) / 2 / (time.processMs / perRepeat));
    }
    const ms = median(project);
    const bareMs = median(bare);
    const ratio = median(ratios);
    const sameTorquesRatio = median(sameTorquesRatios);
    const processRatio = median(processRatios);
    const range = (values: number[]) => `${Math.min(...values).toFixed(2)}–${Math.max(...values).toFixed(2)}`;
    single[type] = {
      dt: settings.dt,
      evaluationsPerSecond: 1000 / ms,
      microsecondsPerStep: (ms * 1000) / steps,
      bareEvaluationsPerSecond: 1000 / bareMs,
      ratioToBare: ratio,
      ratioToBareSameTorques: sameTorquesRatio,
      processRatioToBare: processRatio,
    };
    log(
      `type ${type} at dt 1/${Math.round(1 / settings.dt)} s: ${(1000 / ms).toFixed(1)} evaluations/s on one thread (${((ms * 1000) / steps).toFixed(1)} µs per step); ` +
        `bare loop ${(1000 / bareMs).toFixed(1)}; ratio ${ratio.toFixed(2)} (repeats ${range(ratios)}); ` +
        `ratio to the bare loop with the same torques ${sameTorquesRatio.toFixed(2)} (${range(sameTorquesRatios)}); ` +
        `in the process's CPU time ${processRatio.toFixed(2)} (${range(processRatios)})`,
    );
  }

  /** The CPU cost of settings `b` over settings `a` for one type: each genome in both (the other
   *  order in every other repeat), so that the machine's load falls on both alike, each evaluation
   *  timed in the process's CPU time (finer than the thread's clock); the cost is the median over repeats of the ratio of their sums. */
  const abCost = (type: IndividualType, a: SimulationSettings, b: SimulationSettings) => {
    const genomes = Array.from({ length: perRepeat }, () => randomGenes(type, rng));
    const times = { a: [] as number[], b: [] as number[] };
    const ratios: number[] = [];
    for (let r = 0; r < repeats; r++) {
      const sums = { a: 0, b: 0 };
      const order = r % 2 === 0 ? (['a', 'b'] as const) : (['b', 'a'] as const);
      for (const genes of genomes) {
        for (const which of order) {
          sums[which] += timed(() => simulate(ammo, type, genes, which === 'a' ? a : b)).processMs;
        }
      }
      times.a.push(sums.a / perRepeat);
      times.b.push(sums.b / perRepeat);
      ratios.push(sums.b / sums.a);
    }
    return { aMs: median(times.a), bMs: median(times.b), cost: median(ratios) - 1 };
  };

  // Contact from the manifolds (docs/MODEL.md §6.1) against the height contact.
  const contact: Record<string, { heightMs: number; manifoldMs: number; cost: number }> = {};
  for (const type of INDIVIDUAL_TYPES) {
    const { aMs, bMs, cost } = abCost(
      type,
      settingsForType(type, { contact: 'height' }),
      settingsForType(type, { contact: 'manifold' }),
    );
    contact[type] = { heightMs: aMs, manifoldMs: bMs, cost };
    log(
      `type ${type}, contact height ${aMs.toFixed(2)} ms, manifold ${bMs.toFixed(2)} ms CPU per evaluation: ` +
        `reading the manifolds costs ${(100 * cost).toFixed(1)} %`,
    );
  }

  // Limits armed every step (speculative, the runs before "near") against armed near them only.
  const limitModes: Record<string, { speculativeMs: number; nearMs: number; saving: number }> = {};
  for (const type of INDIVIDUAL_TYPES) {
    const { aMs, bMs, cost } = abCost(
      type,
      settingsForType(type, { limits: 'speculative' }),
      settingsForType(type, { limits: 'near' }),
    );
    limitModes[type] = { speculativeMs: aMs, nearMs: bMs, saving: -cost };
    log(
      `type ${type}, limits speculative ${aMs.toFixed(2)} ms, near ${bMs.toFixed(2)} ms CPU per evaluation: ` +
        `arming them only near the limits saves ${(-100 * cost).toFixed(1)} %`,
    );
  }

  // Joint limits (docs/MODEL.md §2.1): the worst overrun of any hinge past the limits its body
  // declares, over whole evaluations of random genomes of every type, half of them with every
  // amplitude and constant at its range's edge (the largest torques); apart for the part of each
  // evaluation after its first fall, where a body lying on the ground has the ground pressing its
  // legs against their limits as well as its torques.
  const worst = { before: { overrun: 0, where: '' }, after: { overrun: 0, where: '' } };
  for (const knee of ['thesis', 'anatomical'] as const) {
    for (const type of INDIVIDUAL_TYPES) {
      const limitSettings = settingsForType(type, { knee });
      const hinges = bodyOf(type, limitSettings).joints.flatMap((joint) => {
        const limits = joint.kind === 'hinge' ? joint.axes[0]?.limits : null;
        return limits ? [{ name: joint.name, ...limits }] : [];
      });
      const specs = typeInfo(type).genes;
      for (let k = 0; k < 8; k++) {
        const genes = randomGenes(type, rng).map((g, i) =>
          k % 2 === 1 && /\.(a\d*|b\d*|amplitude|constant)$/.test(specs[i]!.name)
            ? rng.next() < 0.5
              ? specs[i]!.min
              : specs[i]!.max
            : g,
        );
        const evaluation = simulate(ammo, type, genes, limitSettings, { trace: true });
        const fallHeight = FALL_HEIGHT_FRACTION * evaluation.reference.pelvisHeight;
        let fallen = false;
        for (const s of evaluation.trace!) {
          const angles = s.joints as unknown as Record<string, number>;
          fallen ||= s.pelvisHeight < fallHeight;
          const record = fallen ? worst.after : worst.before;
          for (const hinge of hinges) {
            const angle = angles[hinge.name]!;
            const overrun = Math.max(hinge.low - angle, angle - hinge.high);
            if (overrun > record.overrun) {
              record.overrun = overrun;
              record.where = `type ${type}'s ${hinge.name}, ${knee} knee`;
            }
          }
        }
      }
    }
  }
  const overrunText = (r: { overrun: number; where: string }) =>
    r.where === '' ? 'none' : `${r.overrun.toFixed(3)} rad (${r.where})`;
  log(
    `joint limits: worst overrun of a body's declared limits ${overrunText(worst.before)} before a fall, ${overrunText(worst.after)} after one`,
  );

  // The person body in 3D against type 8's planar one (issue 32's speed): each held at its start
  // pose by the same PD for a 4 s run at type 8's step, standing and then toppling onto the ground.
  const holdRun = (body: BodyDescription, settings: SimulationSettings): void => {
    const world = new HumanoidWorld(ammo, { ...settings, body });
    try {
      const controller = createHoldPoseController(body, personHoldGains, settings.dt);
      const sample = world.emptySample();
      world.sample(sample, 0);
      const steps = stepsPerRun(settings);
      for (let k = 0; k < steps; k++) {
        world.applyTorques(controller.torquesAt(k * settings.dt, sample));
        world.step();
        world.sample(sample, (k + 1) * settings.dt);
      }
    } finally {
      world.destroy();
    }
  };
  const personSettings = settingsForType(8);
  const bodies3d = { planar: personBody(), spatial: personBody3d() };
  const holdMs = { planar: [] as number[], spatial: [] as number[] };
  const spatialRatios: number[] = [];
  holdRun(bodies3d.spatial, personSettings);
  for (let r = 0; r < repeats; r++) {
    // planar · 3D · planar, as the bare loops around the project's.
    const batch = (which: 'planar' | 'spatial') =>
      timed(() => {
        for (let i = 0; i < perRepeat; i++) holdRun(bodies3d[which], personSettings);
      }).ms / perRepeat;
    const before = batch('planar');
    const spatialMs = batch('spatial');
    const after = batch('planar');
    holdMs.planar.push(before, after);
    holdMs.spatial.push(spatialMs);
    spatialRatios.push((before + after) / 2 / spatialMs);
  }
  const simulatedPerCpu = (ms: number) => personSettings.seconds / (ms / 1000);
  const hold3d = {
    dt: personSettings.dt,
    planarSimulatedPerCpuSecond: simulatedPerCpu(median(holdMs.planar)),
    spatialSimulatedPerCpuSecond: simulatedPerCpu(median(holdMs.spatial)),
    ratioToPlanar: median(spatialRatios),
  };
  log(
    `person body held by a PD at dt 1/${Math.round(1 / personSettings.dt)} s: planar ${hold3d.planarSimulatedPerCpuSecond.toFixed(0)} simulated s per CPU s, ` +
      `3D ${hold3d.spatialSimulatedPerCpuSecond.toFixed(0)}; ratio 3D to planar ${hold3d.ratioToPlanar.toFixed(2)} ` +
      `(repeats ${Math.min(...spatialRatios).toFixed(2)}–${Math.max(...spatialRatios).toFixed(2)})`,
  );

  const worldTimes: number[] = [];
  for (let r = 0; r < repeats; r++) {
    const start = performance.now();
    for (let i = 0; i < 100; i++) new HumanoidWorld(ammo, settingsForType(3)).destroy();
    worldTimes.push((performance.now() - start) / 100);
  }
  const worldMs = median(worldTimes);
  log(`build and free one world: ${(worldMs * 1000).toFixed(0)} µs`);

  // Parallel: the same generation-sized batches of type 3 through the pool.
  const settings = settingsForType(3);
  const batch = Array.from({ length: 50 }, () => randomGenes(3, rng));
  const poolRate = async (size: number) => {
    const pool = new EvaluatorPool(spawnNodeWorker, { size });
    try {
      await pool.evaluate(3, settings, batch.slice(0, size * 2));
      const rates: number[] = [];
      for (let r = 0; r < repeats; r++) {
        const start = performance.now();
        await pool.evaluate(3, settings, batch);
        rates.push(batch.length / ((performance.now() - start) / 1000));
      }
      return median(rates);
    } finally {
      pool.terminate();
    }
  };
  const one = await poolRate(1);
  log(`pool, 1 worker: ${one.toFixed(1)} evaluations/s`);
  const all = await poolRate(workers);
  const efficiency = all / (one * workers);
  log(`pool, ${workers} workers: ${all.toFixed(1)} evaluations/s, parallel efficiency ${efficiency.toFixed(2)}`);
  // The default worker count runs the thesis-sized run; the GA re-evaluates none of its elite.
  const defaultWorkers = defaultWorkerCount();
  const defaultRate = defaultWorkers === workers ? all : defaultWorkers === 1 ? one : await poolRate(defaultWorkers);
  const thesisRunSeconds = THESIS_RUN_EVALUATIONS / defaultRate;
  log(
    `a thesis-sized run (type 3, 1000 generations of 50, 4 s at dt 1/${Math.round(1 / settings.dt)} s) with the default ${defaultWorkers} workers: ` +
      `about ${(thesisRunSeconds / 60).toFixed(1)} min at ${defaultRate.toFixed(1)} evaluations/s` +
      (defaultWorkers === workers ? '' : `; with ${workers} workers about ${(THESIS_RUN_EVALUATIONS / all / 60).toFixed(1)} min`),
  );
  if (args.json) {
    process.stdout.write(
      `${JSON.stringify({
        repeats,
        clock: clock.name,
        single,
        hold3d,
        contact,
        limitModes,
        limits: { overrunBeforeFall: worst.before, overrunAfterFall: worst.after },
        worldMicroseconds: worldMs * 1000,
        pool: { type: 3 as IndividualType, dt: settings.dt, oneWorker: one, workers, allWorkers: all, efficiency },
        thesisRun: {
          type: 3,
          workers: defaultWorkers,
          evaluations: THESIS_RUN_EVALUATIONS,
          evaluationsPerSecond: defaultRate,
          estimatedSeconds: thesisRunSeconds,
        },
      })}\n`,
    );
  }
});
