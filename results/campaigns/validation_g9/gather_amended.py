"""Round 3 (amended) of the validation: the runs of generalist9 behind each validation
design's limit by the amended rule, gathered from the campaigns that flew them into one
folder that edt-gym select reads (runs/val_g9_amended). Rows are copied, never changed."""
import json
from pathlib import Path

from campaigns.engine import write_parquet

LIMITS = {"validation 01": "25", "validation 02": "8", "validation 03": "20",
          "validation 04": "25", "validation 05": "20", "validation 06": "12"}
SOURCES = ["runs/val_g9_s01_chi25", "runs/val_g9_s2_chi25", "runs/val_g9_s01_chi12",
           "runs/val_g9_s2_chi12", "runs/val_g9_s01_chi20", "runs/val_g9_s2_chi20",
           "runs/val_g9_s2_chi20_05", "runs/val_g9_amend_chi8", "runs/val_g9_amend_chi25"]
rows, seen = [], set()
for folder in SOURCES:
    for line in open(Path(folder) / "runs.jsonl"):
        r = json.loads(line)
        if r["policy"].split(":")[1] != LIMITS[r["case"]]:
            continue
        key = (r["policy"], r["case"], r["start"])
        assert key not in seen, key
        seen.add(key)
        rows.append(r)
out = Path("runs/val_g9_amended")
out.mkdir(exist_ok=True)
spec = json.loads(open("runs/val_g8_s2/campaign.json").read())
spec.update(policies=sorted({r["policy"] for r in rows}), name="val_g9_amended",
            sources=SOURCES)
(out / "campaign.json").write_text(json.dumps(spec, indent=1))
write_parquet(out / "runs.parquet", rows)
print(len(rows), "rows")  # noqa: T201 - a one-off script's report
