// Types for the e2e tests, which import the plain-JS static server.
export interface StaticServer {
  url: string;
  requests: { path: string; status: number }[];
  close(): Promise<void>;
}
export function serveStatic(root: string, options?: { prefix?: string; port?: number }): Promise<StaticServer>;
