// npm run gait -- --from FILE.json [--json]
// The gait lab (src/core/gait-lab.ts): a walker's 30 s replay judged as a biomechanist would, and
// its hip, knee and ankle over the gait cycle against a published curve (src/core/gait-reference.ts).
import { gaitLab, gaitLabInput } from '../core/gait-lab.ts';
import { REFERENCE_SOURCE, referenceCorrelations } from '../core/gait-reference.ts';
import { bodyOf, INDIVIDUAL_TYPE_TABLE } from '../core/individual-types.ts';
import { resolveSettings } from '../core/settings.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { REPLAY_SECONDS, replayWalker } from '../physics/replay.ts';
import { UsageError, parseCommand, runMain } from './cli.ts';
import { readWalkFile } from './run-file.ts';

runMain('gait', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run gait --',
    summary: `Replays a walker ${REPLAY_SECONDS} s and reads its gait from the trace: contacts, timing, torques, effort, joint curves.`,
    flags: {
      from: { type: 'string', value: 'FILE.json', help: "the walker: the page's export, a preset, or a run's best" },
      skip: { type: 'string', value: 'S', help: "leave out the walk's first S seconds (its start)", default: '3' },
      json: { type: 'boolean', help: 'print the report as JSON' },
    },
  });
  if (!args.from) throw new UsageError('--from is required');
  const from = Number(args.skip);
  if (args.skip.trim() === '' || !Number.isFinite(from) || from < 0 || from >= REPLAY_SECONDS)
    throw new UsageError(`--skip must be a time of 0 to ${REPLAY_SECONDS} s, got '${args.skip}'`);
  const { walk } = readWalkFile(args.from);
  const settings = resolveSettings(walk.settings);
  const ammo = await loadAmmoNode();
  const { result } = replayWalker(ammo, walk.type, walk.genes, { ...settings, contact: 'manifold' }, { trace: true });
  const body = bodyOf(walk.type, settings);
  const report = gaitLab({ ...gaitLabInput(body, result.trace!, INDIVIDUAL_TYPE_TABLE[walk.type].torqueCaps), from });
  const correlations = referenceCorrelations(report.curves);
  const fell = result.diagnostics.fallTime;
  if (args.json) {
    process.stdout.write(
      `${JSON.stringify({ body: body.name, fallTime: fell, ...report, reference: REFERENCE_SOURCE, correlations })}\n`,
    );
    return;
  }
  const out = (line: string) => process.stdout.write(`${line}\n`);
  const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
  const n = (x: number | null, digits = 2) => (x === null || !Number.isFinite(x) ? '—' : x.toFixed(digits));
  out(
    `type ${walk.type} (${body.name} body), ${REPLAY_SECONDS} s replay read from ${n(report.from, 1)} s: ${fell === null ? 'no fall' : `falls at ${fell.toFixed(2)} s`}`,
  );
  out(`  ${n(report.distance)} m at ${n(report.speed)} m/s; ${report.steps} touch-downs, ${report.strides} strides`);
  out(`  cadence ${n(report.cadence)} steps/s, step ${n(report.stepLength)} m (${n(report.stepLengthLegs)} leg lengths)`);
  out(
    `  duty factor ${n(report.dutyFactor, 3)}; double support ${pct(report.doubleSupport)} of the time, in ${report.stridesWithDoubleSupport} of ${report.strides} strides`,
  );
  out(
    `  both feet off ${pct(report.flight)} (longest ${(1000 * report.longestFlight).toFixed(0)} ms), a flight in ${report.stridesWithFlight} strides`,
  );
  out(
    `  first contact on the heel: ${report.heelFirst === null ? '— (no ankle in the trace)' : pct(report.heelFirst)}; centre of pressure travels ${n(100 * report.copTravel, 1)} cm a stance`,
  );
  out(`  stance knee ${n(report.midStanceKnee, 1)}° at mid-stance; swing knee peak ${n(report.swingKneePeak, 1)}°`);
  out(
    `  torques: RMS change ${n(report.torqueChangeRms)} N·m a step; at a cap ${pct(report.timeAtTorqueCap)} of the time (the worst joint); at a joint limit ${pct(report.timeAtJointLimit)}`,
  );
  out(`  cost of transport (positive joint work / m·g·d): ${n(report.costOfTransport, 3)}`);
  out(
    `  against ${REFERENCE_SOURCE}: r hip ${n(correlations.hip)}, knee ${n(correlations.knee)}, ankle ${n(correlations.ankle)}`,
  );
});
