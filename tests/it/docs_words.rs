//! The documentation names each quantity one way: the specific force is g − a (9.81 m/s² downwards on a still
//! deck); an accelerometer reads its opposite, a − g, which is never called by that name.

use std::path::Path;

#[test]
fn the_specific_force_is_g_minus_a_in_every_document() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    files.push(root.join("README.md"));
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap().replace('\n', " ");
        assert!(
            !text.contains("apparent gravity"),
            "{}: g − a is the specific force",
            file.display()
        );
        for sentence in text.split(". ") {
            let names_a_minus_g = sentence.contains("a − g") && !sentence.contains("g − a");
            assert!(
                !(names_a_minus_g && sentence.contains("specific force")),
                "{}: a − g called the specific force: {sentence}",
                file.display()
            );
        }
    }
}
