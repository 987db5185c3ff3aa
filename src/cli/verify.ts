// npm run verify [-- --json] [--cube-dt S] [--sphere-dt S] [--sphere-gap M] [--no-loss-speed] [--help]
// Runs the thesis's physics verification experiments (§2.1.2) and prints both tables.
import { loadAmmoNode } from '../physics/ammo-node.ts';
import { formatReport } from '../verification/format.ts';
import { runVerification } from '../verification/report.ts';
import { numberOption, parseCommand, runMain } from './cli.ts';

runMain('verify', async () => {
  const args = parseCommand(process.argv.slice(2), {
    usage: 'npm run verify --',
    summary: "Runs the thesis's physics verification experiments (§2.1.2) and prints both tables.",
    flags: {
      json: { type: 'boolean', help: 'the full report (every sample too) as JSON' },
      'cube-dt': {
        type: 'string',
        value: 'S',
        help: 'friction experiment step, s (0.1 s must be whole steps)',
        defaultText: '1/60',
      },
      'sphere-dt': { type: 'string', value: 'S', help: 'restitution experiment step, s', defaultText: '0.001' },
      'sphere-gap': {
        type: 'string',
        value: 'M',
        help: 'gap under the sphere at the start, m',
        defaultText: '3 (its centre 4 m up)',
      },
      'no-loss-speed': { type: 'boolean', help: 'skip the bisection for the restitution-loss speed' },
    },
  });
  const positive = (n: number): boolean => n > 0;
  const cubeStep = numberOption(args['cube-dt'], 'cube-dt', positive);
  const sphereStep = numberOption(args['sphere-dt'], 'sphere-dt', positive);
  const sphereGap = numberOption(args['sphere-gap'], 'sphere-gap', (n) => n >= 0);
  const ammo = await loadAmmoNode();
  const report = runVerification(ammo, {
    friction: cubeStep === undefined ? {} : { timeStep: cubeStep },
    restitution: {
      ...(sphereStep === undefined ? {} : { timeStep: sphereStep }),
      ...(sphereGap === undefined ? {} : { startGap: sphereGap }),
    },
    findLossSpeeds: !args['no-loss-speed'],
  });
  process.stdout.write(`${args.json ? JSON.stringify(report) : formatReport(report)}\n`);
});
