// npm run robustness -- --from FILE.json [--json]
// How a walker holds up (src/physics/robustness.ts): its 30 s walk (distance, pelvis height and
// pitch, touch-downs, lift, slip), ten pushed replays, the slopes, and the largest push it survives.
import { resolveSettings } from '../core/settings.ts';
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { LARGEST_PUSH, missedBars, PUSH_TEST, robustnessReport } from '../physics/robustness.ts';
import { UsageError, parseCommand, runMain } from './cli.ts';
import { readWalkFile } from './run-file.ts';

runMain('robustness', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run robustness --',
    summary: 'Replays a walker 30 s, pushed and on slopes, and prints what its body did.',
    flags: {
      from: { type: 'string', value: 'FILE.json', help: "the walker: the page's export, a preset, or a run's best" },
      json: { type: 'boolean', help: 'print the report as JSON' },
    },
  });
  if (!args.from) throw new UsageError('--from is required');
  const { walk } = readWalkFile(args.from);
  const ammo = await loadAmmoNode();
  const report = robustnessReport(ammo, walk.type, walk.genes, resolveSettings(walk.settings));
  if (args.json) {
    process.stdout.write(`${JSON.stringify(report)}\n`);
    return;
  }
  const w = report.walk;
  const out = (line: string) => process.stdout.write(`${line}\n`);
  out(`30 s walk: ${w.distance.toFixed(2)} m, ${w.fallTime === null ? 'no fall' : `falls at ${w.fallTime.toFixed(2)} s`}`);
  out(`  pelvis: lowest ${w.minPelvisHeightRatio.toFixed(3)}·h0, pitch within ±${w.maxPelvisPitch.toFixed(3)} rad`);
  out(
    `  touch-downs: ${w.touchdowns}, ${(100 * w.alternatingShare).toFixed(1)} % on the other foot; least lift ${w.minLift === null ? '—' : `${(100 * w.minLift).toFixed(1)} cm`}`,
  );
  out(
    `  stance feet slide: ${w.contactSlipShare === null ? '—' : `${(100 * w.contactSlipShare).toFixed(1)} %`} of the distance at their contact points ` +
      `(foot-centre travel while down: ${(100 * w.stanceSlipShare).toFixed(1)} %)`,
  );
  const survived = report.pushes.filter((p) => p.survived).length;
  out(
    `pushes of ${PUSH_TEST.force} N for ${PUSH_TEST.duration} s: ${survived} of ${report.pushes.length} walk on to 30 s (` +
      report.pushes.map((p) => `${p.time}s ${p.force > 0 ? '+' : '−'}${p.survived ? '✓' : '✗'}`).join(' ') +
      ')',
  );
  for (const s of report.slopes)
    out(
      `slope ${s.slope > 0 ? '+' : ''}${s.slope}°: ${s.distance.toFixed(1)} m, ${s.fallTime === null ? 'no fall' : `falls at ${s.fallTime.toFixed(2)} s`}`,
    );
  const missed = missedBars(report);
  out(`the free-pelvis issue's bars: ${missed.length === 0 ? 'every one met' : `missed: ${missed.join(', ')}`}`);
  out(
    `largest push survived at ${LARGEST_PUSH.time} s (bisection, ±${LARGEST_PUSH.resolution} N): forward ${report.largestPush.forward.toFixed(0)} N, back ${report.largestPush.back.toFixed(0)} N`,
  );
});
