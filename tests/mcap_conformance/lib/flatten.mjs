// Flattens a decoded message as walk_export names its CSV columns: nested fields joined with '.',
// array items as [i]; and the CSV cell text walk_export writes for a value.

/** [[path, value], ...] in field order. */
export function flatten(value, path = "", out = []) {
  if (ArrayBuffer.isView(value) || Array.isArray(value)) {
    Array.from(value).forEach((item, i) => flatten(item, `${path}[${i}]`, out));
  } else if (value !== null && typeof value === "object") {
    for (const [key, item] of Object.entries(value)) flatten(item, path ? `${path}.${key}` : key, out);
  } else {
    out.push([path, value]);
  }
  return out;
}

/** Does the CSV cell text stand for this decoded value? (doubles are written to read back exactly) */
export function cellMatches(cell, value) {
  switch (typeof value) {
    case "bigint": return cell === value.toString();
    case "boolean": return cell === (value ? "1" : "0");
    case "string": return cell === value;
    case "number": return cell !== "" && (Number(cell) === value || (Number.isNaN(value) && cell.toLowerCase().includes("nan")));
    default: return false;
  }
}

/** RFC 4180 rows of a CSV text (quoted cells may hold commas, quotes and line breaks). */
export function parseCsv(text) {
  const rows = [];
  let row = [];
  let cell = "";
  let quoted = false;
  for (let i = 0; i < text.length; i += 1) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        cell += '"';
        i += 1;
      } else if (c === '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c === '"') {
      quoted = true;
    } else if (c === ",") {
      row.push(cell);
      cell = "";
    } else if (c === "\n") {
      row.push(cell);
      rows.push(row);
      row = [];
      cell = "";
    } else if (c !== "\r") {
      cell += c;
    }
  }
  if (cell !== "" || row.length > 0) {
    row.push(cell);
    rows.push(row);
  }
  return rows;
}
