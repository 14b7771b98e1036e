fn main() {
    std::process::exit(ptzcov::cli::run())
}
