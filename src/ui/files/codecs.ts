// Codec strings for WebCodecs' VideoEncoder, chosen from the export's size and
// frame rate, and the order in which a container's codecs are tried: WebM
// takes VP9, else VP8; MP4 takes H.264 (High, else Main, else Baseline).
// Invariants: a level is the smallest whose limits hold the frame size and
// the macroblock (or sample) rate, so a valid size never gets a level the
// encoder would refuse for being too small. Pure: unit-tested in Node.
// Cost: O(levels) per call.
import type { ExportFormat } from './exportchoices';

/** mediabunny's name for a codec. */
export type CodecName = 'vp9' | 'vp8' | 'avc';

/** One encoder configuration to ask `VideoEncoder.isConfigSupported` about. */
export interface CodecChoice {
  readonly name: CodecName;
  /** The WebCodecs codec string. */
  readonly codec: string;
  /** Human name for messages. */
  readonly label: string;
}

/** H.264 levels: [level_idc, max frame size in macroblocks, max macroblocks per second] (ITU-T H.264 Table A-1). */
const AVC_LEVELS: readonly (readonly [number, number, number])[] = [
  [0x1e, 1620, 40500], [0x1f, 3600, 108000], [0x20, 5120, 216000], [0x28, 8192, 245760], [0x2a, 8704, 522240],
  [0x32, 22080, 589824], [0x33, 36864, 983040], [0x34, 36864, 2073600], [0x3c, 139264, 4177920],
];

/** VP9 levels: [level (tens and units), max picture size in luma samples, max luma sample rate] (VP9 levels table). */
const VP9_LEVELS: readonly (readonly [number, number, number])[] = [
  [30, 552960, 20736000], [31, 983040, 36864000], [40, 2228224, 83558400], [41, 2228224, 160432128],
  [50, 8912896, 311951360], [51, 8912896, 588251136], [52, 8912896, 1176502272], [60, 35651584, 1176502272],
  [61, 35651584, 2353004544], [62, 35651584, 4706009088],
];

const hex2 = (n: number) => n.toString(16).padStart(2, '0');

/** The H.264 level_idc for width x height at fps (the largest level when none fits). */
export function avcLevel(width: number, height: number, fps: number): number {
  const mbs = Math.ceil(width / 16) * Math.ceil(height / 16);
  const level = AVC_LEVELS.find(([, frame, rate]) => mbs <= frame && mbs * fps <= rate);
  return (level ?? AVC_LEVELS[AVC_LEVELS.length - 1])[0];
}

/** The VP9 level (e.g. 31 for 3.1) for width x height at fps. */
export function vp9Level(width: number, height: number, fps: number): number {
  const samples = width * height;
  const level = VP9_LEVELS.find(([, size, rate]) => samples <= size && samples * fps <= rate);
  return (level ?? VP9_LEVELS[VP9_LEVELS.length - 1])[0];
}

/** The codecs to try for a container, best first. */
export function codecCandidates(format: ExportFormat, width: number, height: number, fps: number): CodecChoice[] {
  if (format === 'webm') {
    return [
      { name: 'vp9', codec: `vp09.00.${vp9Level(width, height, fps)}.08`, label: 'VP9' },
      { name: 'vp8', codec: 'vp8', label: 'VP8' },
    ];
  }
  const level = hex2(avcLevel(width, height, fps));
  return [
    { name: 'avc', codec: `avc1.6400${level}`, label: 'H.264 High' },
    { name: 'avc', codec: `avc1.4d00${level}`, label: 'H.264 Main' },
    { name: 'avc', codec: `avc1.4200${level}`, label: 'H.264 Baseline' },
  ];
}

/** What a container is called in messages. */
export function formatLabel(format: ExportFormat): string {
  return format === 'webm' ? 'WebM (VP9 or VP8)' : 'MP4 (H.264)';
}
