// Plain-text tables of a verification report, for the command line.
import type { FrictionResult } from './friction.ts';
import type { LossSpeedFinding, RestitutionComparison, VerificationReport } from './report.ts';

/** Left-aligned first column, right-aligned others, two spaces between columns. */
export function formatTable(header: string[], rows: string[][]): string {
  const widths = header.map((title, column) => Math.max(title.length, ...rows.map((row) => (row[column] ?? '').length)));
  const line = (cells: string[]): string =>
    cells
      .map((cell, column) => (column === 0 ? cell.padEnd(widths[column] ?? 0) : cell.padStart(widths[column] ?? 0)))
      .join('  ')
      .trimEnd();
  return [line(header), line(widths.map((width) => '-'.repeat(width))), ...rows.map(line)].join('\n');
}

/** A step in s: as written when short (0.001), as 1/n when it is one (1/60, not 0.01667). */
export function formatTimeStep(seconds: number): string {
  const written = `${seconds}`;
  if (written.length <= 6) return written;
  const inverse = Math.round(1 / seconds);
  return Math.abs(1 / inverse - seconds) < 1e-12 ? `1/${inverse}` : seconds.toPrecision(4);
}

/** Fixed-point, without the "-0.0000" of a tiny negative number. */
export function fixed(value: number | undefined, digits: number): string {
  if (value === undefined) return '—';
  const text = value.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text;
}

/** A velocity in m/s: fixed-point when readable, else exponential (the residuals are ~1e-5). */
export function formatVelocity(value: number): string {
  return Math.abs(value) >= 0.001 || value === 0 ? fixed(value, 4) : value.toExponential(1);
}

/** The friction table's cells, one row per case, as the command line and the page show them. */
export function frictionRows(results: readonly FrictionResult[]): string[][] {
  return results.map((result) => [
    `${result.frictionCase.initialSpeed}`,
    result.frictionCase.friction.toFixed(2),
    fixed(result.stopTime, 3),
    result.analyticStopTime.toFixed(3),
    result.stopDistance.toFixed(4),
    result.analyticStopDistance.toFixed(4),
    (result.stopDistance - result.analyticStopDistance).toFixed(4),
    result.maxGap.toFixed(4),
  ]);
}

export function formatFrictionTable(results: readonly FrictionResult[]): string {
  const rows = frictionRows(results);
  return formatTable(
    ['v_i m/s', 'μ_d', 't_stop sim s', 'analytic s', 'x_stop sim m', 'analytic m', 'Δx_stop m', 'max |Δx| m'],
    rows,
  );
}

/** The restitution table's cells, one row per case beside Table 1's; the contact gap in m or mm. */
export function restitutionRows(comparisons: readonly RestitutionComparison[], gapUnit: 'm' | 'mm'): string[][] {
  return comparisons.map(({ result, thesis }) => [
    `${result.restitutionCase.initialVelocity}`,
    `${result.restitutionCase.restitution}`,
    formatVelocity(result.finalVelocity),
    fixed(result.measuredRestitution, 4),
    fixed(result.relativeError, 3),
    thesis ? `${thesis.finalVelocity}` : '—',
    thesis ? `${thesis.measuredRestitution}` : '—',
    thesis ? `${thesis.relativeError}` : '—',
    gapUnit === 'm'
      ? fixed(result.firstContactGap, 4)
      : fixed(result.firstContactGap === undefined ? undefined : result.firstContactGap * 1000, 1),
  ]);
}

export function formatRestitutionTable(comparisons: readonly RestitutionComparison[]): string {
  const rows = restitutionRows(comparisons, 'm');
  return formatTable(['v_i m/s', 'e', 'v_f m/s', 'e_meas', 'ε_rel', '| thesis v_f', 'e_meas', 'ε_rel', '| contact gap m'], rows);
}

export function formatLossSpeeds(findings: readonly LossSpeedFinding[]): string {
  const rows = findings.map(({ search, modelSpeed }) => [
    `${search.search.restitution}`,
    search.status === 'found' ? fixed(search.lossSpeed, 2) : search.status,
    `${search.bracket[0].toFixed(2)}–${search.bracket[1].toFixed(2)}`,
    modelSpeed.toFixed(2),
  ]);
  return formatTable(['e', 'loss speed m/s', 'bracket m/s', 'B/((1+e)Δt) m/s'], rows);
}

export function formatReport(report: VerificationReport): string {
  const friction = report.friction[0]?.settings;
  const restitution = report.restitution[0]?.result.settings;
  const parts = [
    `Friction: 1 kg cube of side ${friction?.cubeSide} m, Δt = ${friction ? formatTimeStep(friction.timeStep) : '?'} s, g = ${friction?.gravity} m/s²,`,
    'against x(t) = v_i·t − ½·μ_d·g·t² until the stop (thesis eq. 4). The thesis shows these only as Figs. 2–4.',
    '',
    formatFrictionTable(report.friction),
    '',
    `Restitution: 1 kg sphere of radius ${restitution?.sphereRadius} m, g = 0, Δt = ${restitution?.timeStep} s, start gap ${restitution?.startGap} m,`,
    "e_meas = v_f/|v_i| (eq. 5), ε_rel = (e − e_meas)/e (eq. 6); beside it the thesis's Table 1. 'contact gap' is",
    'the distance at which Bullet first found the contact point (> 0: still apart).',
    '',
    formatRestitutionTable(report.restitution),
  ];
  if (report.lossSpeeds.length > 0) {
    parts.push(
      '',
      `Restitution-loss speed (bisection over v_i, ${report.lossSpeeds[0]?.search.search.startPhases} start gaps per speed): below it e is lost`,
      `from every start; contact breaking threshold B = ${report.contactBreakingThreshold.toFixed(5)} m (measured).`,
      '',
      formatLossSpeeds(report.lossSpeeds),
    );
  }
  return parts.join('\n');
}
