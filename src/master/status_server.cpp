#include "gaitswarm/master/status_server.hpp"

#include <atomic>

#include "gaitswarm/common/log.hpp"

// Boost.Beast 1.74 trips the same GCC 12 flow warnings as Asio (see gaitswarm/net/asio.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#pragma GCC diagnostic pop

namespace gaitswarm::master {

namespace asio = net::asio;
namespace beast = boost::beast;
namespace http = beast::http;

namespace {

auto log() { return logger("status"); }

constexpr std::size_t kMaxConnections = 32;
constexpr std::uint32_t kHeaderLimit = 8 * 1024;
constexpr auto kClientDeadline = std::chrono::seconds(10);

}  // namespace

struct StatusServer::State : std::enable_shared_from_this<StatusServer::State> {
  State(asio::any_io_executor ex, const net::tcp::endpoint& ep, Provider p)
      : acceptor(ex, ep), provider(std::move(p)) {}

  net::tcp::acceptor acceptor;
  Provider provider;
  std::atomic<std::size_t> connections{0};
  bool closed = false;

  void accept();
};

namespace {

using Response = http::response<http::string_body>;

Response make_response(http::status status, unsigned version, std::string body, const char* type) {
  Response res{status, version};
  res.set(http::field::server, "gaitswarm-master");
  res.set(http::field::content_type, type);
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(false);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

/// One HTTP exchange: read one request (bounded), answer it, close.
class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(net::tcp::socket sock, std::shared_ptr<StatusServer::State> server)
      : stream_(std::move(sock)), server_(std::move(server)) {}
  ~Connection() { server_->connections.fetch_sub(1); }

  void start() {
    parser_.header_limit(kHeaderLimit);
    parser_.body_limit(0);
    stream_.expires_after(kClientDeadline);
    http::async_read(stream_, buffer_, parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout) return close();
    if (ec) {
      log()->debug("dropping a status client: {}", ec.message());
      res_ = make_response(http::status::bad_request, 11, "bad request: " + ec.message() + "\n", "text/plain");
      return write();
    }
    const auto& req = parser_.get();
    const unsigned v = req.version();
    if (server_->closed) {
      res_ = make_response(http::status::service_unavailable, v, "the run has finished\n", "text/plain");
    } else if (req.method() != http::verb::get && req.method() != http::verb::head) {
      res_ = make_response(http::status::method_not_allowed, v, "only GET and HEAD\n", "text/plain");
      res_.set(http::field::allow, "GET, HEAD");
    } else {
      const std::string target(req.target());
      const std::string path = target.substr(0, target.find('?'));
      if (path == "/" || path == "/index.html") {
        res_ = make_response(http::status::ok, v, StatusServer::page(), "text/html; charset=utf-8");
      } else if (path == "/status.json") {
        std::string body;
        try {
          body = server_->provider().dump() + "\n";
        } catch (const std::exception& e) {
          res_ = make_response(http::status::internal_server_error, v, std::string(e.what()) + "\n", "text/plain");
          return write();
        }
        res_ = make_response(http::status::ok, v, std::move(body), "application/json");
      } else {
        res_ = make_response(http::status::not_found, v, "not found; try / or /status.json\n", "text/plain");
      }
      if (req.method() == http::verb::head) {
        const auto length = res_.body().size();
        res_.body().clear();
        res_.content_length(length);
      }
    }
    write();
  }

  void write() {
    stream_.expires_after(kClientDeadline);
    http::async_write(stream_, res_, [self = shared_from_this()](beast::error_code, std::size_t) { self->close(); });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(net::tcp::socket::shutdown_send, ignored);
    stream_.socket().close(ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_{kHeaderLimit};
  http::request_parser<http::empty_body> parser_;
  Response res_;
  std::shared_ptr<StatusServer::State> server_;
};

}  // namespace

void StatusServer::State::accept() {
  acceptor.async_accept([self = shared_from_this()](boost::system::error_code ec, net::tcp::socket sock) {
    if (self->closed) return;
    if (!ec) {
      if (self->connections.load() >= kMaxConnections) {
        log()->warn("status page: {} connections open, refusing another", kMaxConnections);
        boost::system::error_code ignored;
        sock.close(ignored);
      } else {
        self->connections.fetch_add(1);
        std::make_shared<Connection>(std::move(sock), self)->start();
      }
    } else if (ec == asio::error::operation_aborted) {
      return;
    }
    self->accept();
  });
}

StatusServer::StatusServer(asio::any_io_executor executor, const net::tcp::endpoint& listen, Provider provider)
    : state_(std::make_shared<State>(std::move(executor), listen, std::move(provider))) {
  state_->accept();
}

StatusServer::~StatusServer() { close(); }

std::uint16_t StatusServer::port() const { return state_->acceptor.local_endpoint().port(); }

void StatusServer::close() {
  if (state_->closed) return;
  state_->closed = true;
  boost::system::error_code ignored;
  state_->acceptor.close(ignored);
}

}  // namespace gaitswarm::master
