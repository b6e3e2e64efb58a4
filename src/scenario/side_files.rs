//! The files a scenario names beside itself: a GeoJSON centreline
//! (`fairway.centreline_geojson`), an arrival schedule (`demand.file`) and
//! the ferries' timetables (`traffic.crossing.file`).
//! The loaders read them, bounded in size, from the scenario file's folder;
//! parsing then only looks them up, so that it is pure: the same text and
//! files give the same scenario, and a scenario given as text reads
//! nothing.

use std::io::Read;
use std::path::Path;

use crate::geometry::lonlat;
use crate::model::domain;

/// One file a scenario names, as read.
#[derive(Debug, Clone, PartialEq)]
struct SideFile {
    /// The name as the scenario writes it.
    written: String,
    /// The path it was read from, for messages.
    shown: String,
    /// Its bytes, or why they could not be read.
    contents: Result<Vec<u8>, String>,
}

/// The side files of one scenario text.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SideFiles {
    files: Vec<SideFile>,
}

impl SideFiles {
    /// No files: for a scenario given as text.
    pub fn none() -> Self {
        Self::default()
    }

    /// The files `text` (a scenario read from `source_name`) names, read
    /// from the folder of `source_name`, each within its size limit. A text
    /// that is not TOML names none (parsing then says why).
    pub fn beside(source_name: &str, text: &str) -> Self {
        let Ok(table) = toml::from_str::<toml::Table>(text) else {
            return Self::none();
        };
        let folder = Path::new(source_name).parent().unwrap_or(Path::new(""));
        let mut files = Vec::new();
        let named = |section: &str, key: &str| -> Option<String> {
            table
                .get(section)?
                .as_table()?
                .get(key)?
                .as_str()
                .map(str::to_string)
        };
        if let Some(name) = named("fairway", "centreline_geojson") {
            files.push(read(folder, name, lonlat::MAX_BYTES));
        }
        let schedule = table
            .get("demand")
            .and_then(toml::Value::as_table)
            .is_some_and(|d| d.get("kind").and_then(toml::Value::as_str) == Some("schedule"));
        if schedule && let Some(name) = named("demand", "file") {
            files.push(read(folder, name, domain::MAX_SCHEDULE_BYTES));
        }
        // Each crossing's timetable.
        let crossings = table
            .get("traffic")
            .and_then(|t| t.get("crossing"))
            .and_then(toml::Value::as_array);
        for name in crossings
            .into_iter()
            .flatten()
            .filter_map(|c| c.get("file")?.as_str())
        {
            if !files.iter().any(|f| f.written == name) {
                files.push(read(folder, name.to_string(), domain::MAX_SCHEDULE_BYTES));
            }
        }
        Self { files }
    }

    /// The file the scenario writes as `written`: the path it was read
    /// from and its bytes, or the message to give.
    pub fn get(&self, written: &str) -> Result<(&str, &[u8]), String> {
        let file = self
            .files
            .iter()
            .find(|f| f.written == written)
            .ok_or_else(|| {
                format!(
                    "cannot read {written}: a scenario given as text reads no files; load it from \
                 its file"
                )
            })?;
        let bytes = file.contents.as_ref().map_err(Clone::clone)?;
        Ok((&file.shown, bytes))
    }
}

/// Reads `written` from `folder`, at most `max_bytes`.
fn read(folder: &Path, written: String, max_bytes: u64) -> SideFile {
    let path = folder.join(&written);
    let shown = path.display().to_string();
    let contents = (|| {
        let cannot = |e: std::io::Error| format!("cannot read {shown}: {e}");
        let size = std::fs::metadata(&path).map_err(cannot)?.len();
        if size > max_bytes {
            return Err(format!(
                "{shown} is {size} bytes; at most {max_bytes} are read"
            ));
        }
        let mut bytes = Vec::new();
        std::fs::File::open(&path)
            .map_err(cannot)?
            .take(max_bytes + 1)
            .read_to_end(&mut bytes)
            .map_err(cannot)?;
        if bytes.len() as u64 > max_bytes {
            return Err(format!(
                "{shown} is more than {max_bytes} bytes; at most {max_bytes} are read"
            ));
        }
        Ok(bytes)
    })();
    SideFile {
        written,
        shown,
        contents,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_a_scenario_names_are_read_from_its_folder() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("line.geojson"), "{}").unwrap();
        std::fs::write(dir.path().join("arrivals.csv"), "arrival_s,lpp_m\n").unwrap();
        let source = dir.path().join("s.toml");
        let source = source.to_str().unwrap();
        let text = "[fairway]\ncentreline_geojson = \"line.geojson\"\n\
                    [demand]\nkind = \"schedule\"\nfile = \"arrivals.csv\"\n";
        let files = SideFiles::beside(source, text);
        let (shown, bytes) = files.get("line.geojson").unwrap();
        assert!(shown.ends_with("line.geojson") && bytes == b"{}");
        assert_eq!(files.get("arrivals.csv").unwrap().1, b"arrival_s,lpp_m\n");
        // A file that is not there, and a name the scenario does not write.
        let missing = SideFiles::beside(source, "[fairway]\ncentreline_geojson = \"no.geojson\"\n");
        assert!(
            missing
                .get("no.geojson")
                .unwrap_err()
                .starts_with("cannot read ")
        );
        assert!(
            files
                .get("other.csv")
                .unwrap_err()
                .contains("reads no files")
        );
        // A schedule file under another demand kind is not read.
        let poisson = SideFiles::beside(
            source,
            "[demand]\nkind = \"poisson\"\nfile = \"arrivals.csv\"\n",
        );
        assert!(poisson.get("arrivals.csv").is_err());
    }

    #[cfg(unix)]
    #[test]
    fn a_device_that_never_ends_is_read_only_up_to_the_limit() {
        let file = read(Path::new("/dev"), "zero".into(), 1000);
        assert_eq!(
            file.contents.unwrap_err(),
            "/dev/zero is more than 1000 bytes; at most 1000 are read"
        );
    }
}
