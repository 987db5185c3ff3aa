// How numbers read for people, shared by the command-line tools and the report.

/** A wall-clock duration given in s: "42 s", "2m05s", "1h02m"; "–" when unknown or not finite. */
export function formatDuration(seconds: number | null | undefined): string {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds)) return '–';
  if (seconds < 59.5) return `${seconds.toFixed(0)} s`;
  const s = Math.round(seconds);
  if (s < 3600) return `${Math.floor(s / 60)}m${String(s % 60).padStart(2, '0')}s`;
  return `${Math.floor(s / 3600)}h${String(Math.floor((s % 3600) / 60)).padStart(2, '0')}m`;
}
