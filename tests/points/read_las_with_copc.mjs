// An independent reading of a littoral LAS 1.4 file and its PLY twin with the npm package
// `copc` (its LAS header, VLR, extra-bytes and point-view readers): the header's version, format,
// record length and counts by return against the points read, the extra bytes' names, the WKT,
// and the largest distance between a LAS point (quantised) and the PLY's (doubles), in mm.
//   node read_las_with_copc.mjs FRAME_points.las FRAME_points.ply   (scripts/check-las-npm.sh)
import {Las, Getter} from 'copc';
import {readFileSync} from 'fs';
const [lasPath, plyPath] = process.argv.slice(2);
const bytes = new Uint8Array(readFileSync(lasPath));
const get = async (begin, end) => bytes.slice(begin, end);
const header = Las.Header.parse(await get(0, 375));
const vlrs = await Las.Vlr.walk(get, header);
const ebVlr = Las.Vlr.find(vlrs, 'LASF_Spec', 4);
const eb = Las.ExtraBytes.parse(await Las.Vlr.fetch(get, ebVlr));
const wktVlr = Las.Vlr.find(vlrs, 'LASF_Projection', 2112);
const wkt = new TextDecoder().decode(await Las.Vlr.fetch(get, wktVlr)).replace(/\0+$/, '');
const pointData = bytes.slice(header.pointDataOffset, header.pointDataOffset + header.pointCount * header.pointDataRecordLength);
const view = Las.View.create(pointData, header, eb);
const g = (n) => view.getter(n);
const [X, Y, Z, R, N, C, T, range, ideal] = ['X', 'Y', 'Z', 'ReturnNumber', 'NumberOfReturns', 'Classification', 'GpsTime', 'range', 'ideal_range'].map(g);
const byReturn = new Array(15).fill(0);
for (let i = 0; i < view.pointCount; ++i) byReturn[R(i) - 1]++;
// The PLY's doubles: the same points unquantised.
const ply = readFileSync(plyPath);
const end = ply.indexOf('end_header\n') + 'end_header\n'.length;
const rec = 62; let worst = 0;
for (let i = 0; i < view.pointCount; ++i) {
  const o = end + i * rec;
  const d = Math.hypot(X(i) - ply.readDoubleLE(o), Y(i) - ply.readDoubleLE(o + 8), Z(i) - ply.readDoubleLE(o + 16));
  worst = Math.max(worst, d);
}
console.log(JSON.stringify({version: `${header.majorVersion}.${header.minorVersion}`, format: header.pointDataRecordFormat,
  length: header.pointDataRecordLength, count: header.pointCount, viewCount: view.pointCount,
  byReturnHeader: header.pointCountByReturn.slice(0, 4), byReturnRead: byReturn.slice(0, 4),
  extraBytes: eb.map(e => e.name), wkt: wkt.slice(0, 60), first: [X(0), Y(0), Z(0), R(0), N(0), C(0), T(0), range(0), ideal(0)],
  worstLasVsPlyMm: worst * 1000, globalEncoding: header.globalEncoding}));
