import { execFileSync } from 'node:child_process';

/** A video's packets as ffprobe reads them: each frame's timestamp (text, as ffprobe prints it) and whether it is a key frame. */
export function videoPackets(file) {
  const args = [
    '-v',
    'error',
    '-select_streams',
    'v',
    '-show_entries',
    'packet=pts_time,flags',
    '-of',
    'csv=p=0',
    file,
  ];
  return execFileSync('ffprobe', args)
    .toString()
    .trim()
    .split('\n')
    .map((line) => {
      const [time, flags] = line.split(',');
      return { time, key: flags.startsWith('K') };
    });
}
