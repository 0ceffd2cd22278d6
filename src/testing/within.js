import fs from 'node:fs';
import path from 'node:path';

/** Links followed before a path counts as a loop (Linux's own limit). */
const MAX_LINKS = 40;

/**
 * Where a path leads once every link in it is followed, the part that does not exist yet
 * kept as written: a dangling link leads where a write through it would create the file.
 * Null for a loop of links.
 */
export function realTarget(file) {
  const missing = [];
  let current = path.resolve(file);
  for (let links = 0; links <= MAX_LINKS;) {
    try {
      return path.join(fs.realpathSync(current), ...missing);
    } catch (error) {
      if (error.code === 'ELOOP') return null;
      if (error.code !== 'ENOENT' && error.code !== 'ENOTDIR') throw error;
    }
    let stat = null;
    try {
      stat = fs.lstatSync(current);
    } catch {
      // missing (or under a file): its parent is looked at next
    }
    if (stat?.isSymbolicLink()) {
      // As the system resolves it: from the link's real folder (which exists: lstat found the link).
      current = path.resolve(fs.realpathSync(path.dirname(current)), fs.readlinkSync(current));
      links++;
    } else if (path.dirname(current) === current) {
      return path.join(current, ...missing);
    } else {
      missing.unshift(path.basename(current));
      current = path.dirname(current);
    }
  }
  return null;
}

const contains = (folder, file) =>
  file === folder || file.startsWith(folder.endsWith(path.sep) ? folder : folder + path.sep);

/** Whether `file`, its links followed, stays inside one of `folders` (theirs followed too). */
export function isWithin(file, folders) {
  const target = realTarget(file);
  return target !== null && [folders].flat().some((folder) => contains(realTarget(folder) ?? '\0', target));
}

/**
 * Throws unless `file`, its links followed, stays inside one of `folders`: a golden or an
 * output image that is a link (or lies under one) to somewhere else is neither read nor
 * written. `what` names the file in the message.
 */
export function assertWithin(file, folders, what = 'file') {
  if (isWithin(file, folders)) return;
  const target = realTarget(file);
  const where = [folders]
    .flat()
    .map((folder) => path.resolve(folder))
    .join(' or ');
  throw new Error(
    `refused: the ${what} ${file} ${target ? `leads to ${target}` : 'is a loop of links'}, outside ${where} (links out of the folder are not followed)`,
  );
}
